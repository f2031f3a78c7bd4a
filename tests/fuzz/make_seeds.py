#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the ASF+AMC seeds of fuzz_asfamc (corpus/asfamc): an ASF, the line
'%%AMC%%', then the header and first frames of an AMC (kept small so libFuzzer's
-max_len does not cut them). Sources: tests/data/cmu/asf_amc and the broken
asf_*/amc_* files in tests/data/broken. Re-run after changing those files."""
import os, re
here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, '..', 'data')
out = os.path.join(here, 'corpus', 'asfamc')
SEP = b'\n%%AMC%%\n'

def read(p):
    with open(p, 'rb') as f:
        return f.read()

def amc_head(text, frames):
    """Header plus the first `frames` frames (frame lines are bare integers)."""
    lines = text.splitlines(keepends=True)
    seen = 0
    for i, l in enumerate(lines):
        if re.fullmatch(rb'\s*\d+\s*', l):
            seen += 1
            if seen > frames:
                return b''.join(lines[:i])
    return text

good_asf = read(os.path.join(data, 'cmu', 'asf_amc', '02.asf'))
good_amc = amc_head(read(os.path.join(data, 'cmu', 'asf_amc', '02_01.amc')), 3)
seeds = {}
for name in ('02_01', '02_03', '02_05'):
    seeds['cmu_' + name] = good_asf + SEP + amc_head(read(os.path.join(data, 'cmu', 'asf_amc', name + '.amc')), 3)
seeds['cmu_02_asf_only'] = good_asf
broken = os.path.join(data, 'broken')
for f in sorted(os.listdir(broken)):
    p = os.path.join(broken, f)
    if f.endswith('.asf'):
        seeds[f[:-4]] = read(p) + SEP + good_amc
    elif f.endswith('.amc'):
        seeds[f[:-4]] = good_asf + SEP + amc_head(read(p), 3)
os.makedirs(out, exist_ok=True)
for k, v in seeds.items():
    with open(os.path.join(out, k + '.seed'), 'wb') as f:
        f.write(v)
print(len(seeds), 'seeds, max', max(len(v) for v in seeds.values()), 'bytes')

# BVH seeds (corpus/bvh): the hierarchy and first three frames of every real take,
# with Frames: set to 3, so the fuzzer starts from every exporter's dialect.
bout = os.path.join(here, 'corpus', 'bvh')
os.makedirs(bout, exist_ok=True)
count = 0
for folder in (os.path.join(data, 'bvh'), os.path.join(data, 'cmu', 'bvh')):
    for f in sorted(os.listdir(folder)):
        if not f.endswith('.bvh'):
            continue
        text = read(os.path.join(folder, f))
        m = re.search(rb'Frames:\s*\d+[^\n]*\n[^\n]*Frame Time:[^\n]*\n', text)
        if not m:
            continue
        rows = text[m.end():].splitlines(keepends=True)[:3]
        head = text[:m.start()] + re.sub(rb'Frames:\s*\d+', b'Frames: %d' % len(rows), m.group(0))
        with open(os.path.join(bout, f[:-4] + '_3frames.bvh'), 'wb') as o:
            o.write(head + b''.join(rows))
        count += 1
print(count, 'bvh seeds')
