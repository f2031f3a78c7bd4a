#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds long takes with ground truth by concatenating the annotated CMU takes of tests/data
# (13_29, 13_30, 14_14), for measuring detectors on long takes (docs/EVALUATION.md):
# - whole takes in a rotating order (13_29 13_30 14_14, then 13_30 14_14 13_29, then
#   14_14 13_29 13_30, ...), as many as bring the length nearest to MINUTES;
# - one T-pose row on top (the first take's), the T-pose rows of the others dropped;
# - the hierarchy of the first take (the three share joints and channels; subject 14's
#   offsets differ slightly from subject 13's, which moves its bone angles by a little);
# - ground truth in the format of tests/tools/score_cuts.py: segments shifted, segments with
#   the same label meeting at a join merged, cuts where the label changes.
# Writes OUTDIR/concat-MINUTES.bvh and OUTDIR/concat-MINUTES.json. Write them to /tmp (an hour
# is ~330 MB; never commit them).
#
#   scripts/make-concatenated.sh MINUTES [OUTDIR]      e.g. 2.7, 16 or 60
set -e
cd "$(dirname "$0")/.."
MINUTES="${1:?usage: make-concatenated.sh MINUTES [OUTDIR]}"
OUTDIR="${2:-/tmp}"
exec python3 - "$MINUTES" "$OUTDIR" <<'PY'
import json, os, sys

minutes, outdir = float(sys.argv[1]), sys.argv[2]
takes = ('13_29', '13_30', '14_14')
data = 'tests/data'


def read_bvh(name):
    with open(os.path.join(data, 'cmu', 'bvh', name + '.bvh')) as f:
        lines = f.read().replace('\r', '').split('\n')
    m = lines.index('MOTION')
    frame_time = lines[m + 2].split(':')[1].strip()
    rows = [l for l in lines[m + 3:] if l.strip()]
    return lines[:m], frame_time, rows


bvh = {t: read_bvh(t) for t in takes}
gt = {t: json.load(open(os.path.join(data, 'groundtruth', t + '.json'))) for t in takes}
frame_time = float(bvh[takes[0]][1])
length = {t: len(bvh[t][2]) - 1 for t in takes}          # frames without the T-pose row

seq, r = [], 0
while sum(length[t] for t in seq) * frame_time < minutes * 60 + 60:
    seq += list(takes[r % 3:]) + list(takes[:r % 3])
    r += 1
best, total = 1, 0
for k, t in enumerate(seq, 1):
    total += length[t]
    if abs(total * frame_time - minutes * 60) < abs(sum(length[u] for u in seq[:best]) * frame_time - minutes * 60):
        best = k
seq = seq[:best]

name = 'concat-%g' % minutes
rows, segs, pos = [bvh[seq[0]][2][0]], [], 1
for t in seq:
    rows += bvh[t][2][1:]
    for s in gt[t]['segments']:
        a, b = pos + s['start'] - 1, pos + s['end'] - 1
        if segs and segs[-1]['label'] == s['label'] and segs[-1]['end'] == a - 1:
            segs[-1]['end'] = b
        else:
            segs.append({'start': a, 'end': b, 'label': s['label']})
    pos += length[t]
os.makedirs(outdir, exist_ok=True)
with open(os.path.join(outdir, name + '.bvh'), 'w') as f:
    f.write('\n'.join(bvh[seq[0]][0]) + '\nMOTION\nFrames: %d\nFrame Time: %s\n' % (len(rows), bvh[seq[0]][1]))
    f.write('\n'.join(rows) + '\n')
out = {'take': name, 'parts': seq, 'fps': round(1.0 / frame_time), 'frames': len(rows), 'segments': segs,
       'cuts': [s['start'] for s in segs[1:]]}
with open(os.path.join(outdir, name + '.json'), 'w') as f:
    json.dump(out, f, indent=1)
print('%s: %d takes, %d frames (%.1f min), %d true cuts' % (os.path.join(outdir, name), len(seq), len(rows),
      len(rows) * frame_time / 60, len(out['cuts'])))
PY
