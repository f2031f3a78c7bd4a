#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Nested leave-one-subject-out of the library detector's two settings chosen on scores.

The unknown factor (kAcceptFactor) and the distinct-label ratio (kDistinctRatio) are re-chosen
inside each outer fold, over {1.5, 2, 3} x {0.90, 0.95, 0.99}, by an inner leave-one-subject-out
on the training subjects only (criterion: the mean of the known-frame label accuracy and the
share of unknown-exercise frames left unlabelled, over the plain folds and their drop-one-label
runs; held-out counts averaged over tied settings), then scored on the held-out subject.

The product has no switch for the two constants: to reproduce, build mocapcut-cli with them read
from the environment (XAF, XDR: the two lines that use them in core/retrieval/labellibrary.cpp,
e.g. `(std::getenv("XAF") ? std::atof(std::getenv("XAF")) : kAcceptFactor)`), then
`python3 tests/tools/loso_nested.py`. The cuts do not depend on either setting on these folds.
"""
import itertools
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import loso
AF = (1.5, 2.0, 3.0); DR = (0.90, 0.95, 0.99)
GRID = list(itertools.product(AF, DR))
W = tempfile.mkdtemp(prefix='mocapcut-nested-')
subjects = ['13', '14', '86']
takes = sorted(loso.TAKES)
def of(s): return [t for t in takes if loso.subject(t) == s]
projects = {}
def project(library, drop):
    key = (tuple(library), drop)
    if key not in projects:
        d = os.path.join(W, '%d' % len(projects))
        projects[key] = loso.curate(d, list(library), drop=drop)
    return projects[key]
def detect(take, proj, af, dr):
    env = dict(os.environ, XAF=str(af), XDR=str(dr))
    out = subprocess.run([loso.CLI, 'detect', os.path.join(loso.DATA, loso.TAKES[take]), '--method', 'library', '--library', proj, '--json'],
                         capture_output=True, text=True, env=env, check=True).stdout
    return json.loads(out)
def runs(held, library):
    """(take, project, vocabulary) of the plain fold and its drop-one runs."""
    vocab = loso.vocabulary_of(library)
    out = [(t, (tuple(library), None), vocab) for t in held]
    for t in held:
        for label in sorted({s['label'] for s in loso.ground_truth(t)['segments']} & vocab):
            out.append((t, (tuple(library), label), vocab - {label}))
    return out
def score(rs, af, dr):
    rows = [loso.score_take(t, detect(t, project(*k), af, dr), v) for t, k, v in rs]
    p = loso.pooled(rows)
    return p
def crit(p):
    parts = []
    if p['knownFrames']: parts.append(p['knownRight'] / p['knownFrames'])
    if p['unknownFrames']: parts.append(p['unknownLeft'] / p['unknownFrames'])
    return sum(parts) / len(parts) if parts else 0.0
results = []
for s in subjects:
    train = [u for u in subjects if u != s]
    # inner: leave one training subject out, library = the other training subject
    inner = [r for u in train for r in runs(of(u), [t for v in train if v != u for t in of(v)])]
    outer = runs(of(s), [t for u in train for t in of(u)])
    for t, k, v in inner + outer: project(*k)
    with ThreadPoolExecutor(2) as ex:
        innerScores = dict(zip(GRID, ex.map(lambda g: crit(score(inner, *g)), GRID)))
        outerScores = dict(zip(GRID, ex.map(lambda g: score(outer, *g), GRID)))
    best = max(innerScores.values())
    tied = [g for g in GRID if abs(innerScores[g] - best) < 1e-12]
    avg = {k: sum(outerScores[g][k] for g in tied) / len(tied) for k in outerScores[tied[0]]}
    shipped = outerScores[(2.0, 0.95)]
    results.append((s, tied, avg, shipped))
    print('subject', s, 'chosen', tied, 'inner crit %.3f' % best, flush=True)
    for name, p in (('nested', avg), ('shipped 2/0.95', shipped)):
        kn = p['knownRight'] / p['knownFrames'] if p['knownFrames'] else float('nan')
        un = p['unknownLeft'] / p['unknownFrames'] if p['unknownFrames'] else float('nan')
        print('  %-15s labels known %.3f (%.0f/%d) unknown left %.3f (%.0f/%d)' % (name, kn, p['knownRight'], p['knownFrames'], un, p['unknownLeft'], p['unknownFrames']), flush=True)
for name, idx in (('nested', 2), ('shipped', 3)):
    P = {k: sum(r[idx][k] for r in results) for k in ('knownRight', 'knownFrames', 'unknownLeft', 'unknownFrames')}
    print('POOLED %s labels known %.3f (%.0f/%d) unknown left %.3f (%.0f/%d)' % (name, P['knownRight'] / P['knownFrames'], P['knownRight'], P['knownFrames'], P['unknownLeft'] / P['unknownFrames'], P['unknownLeft'], P['unknownFrames']))
