#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Automatic choice (core/retrieval/detectorchooser), nested: chosen on the library takes
only, then applied to the held-out take, through the product's own CLI.

  automatic_choice.py [--folds take|subject|half]

For each fold of tests/tools/loso.py, the chooser's rule is re-run on the fold's library takes
only: each of them held out from the others (the library detector's proposals, and the change
points), edits counted as a project counts them (curated cut frames, no acceptable windows); the
library when it needs no more edits than the change points. Two variants: the change points at
the shipped sensitivity 0.5 alone (the chooser as it ships), and at 0.3, 0.4, 0.5, 0.6 and 0.7,
0.5 unless another needs strictly fewer edits (measured, dropped: docs/EVALUATION.md). The
held-out take is then proposed with what was chosen and scored as loso.py scores (+-0.5 s,
windows honoured).

MOCAPCUT_CLI and MOCAPCUT_DATA as for loso.py.
"""
import argparse
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
import loso  # noqa: E402
import score_cuts  # noqa: E402

SENSITIVITIES = [0.3, 0.4, 0.5, 0.6, 0.7]
SHIPPED = 0.5
_library = {}
_changepoints = {}


def library_proposal(take, library, workdir):
    key = (take, tuple(sorted(library)))
    if key not in _library:
        d = tempfile.mkdtemp(dir=workdir)
        _library[key] = loso.detect(take, 'library', loso.curate(d, sorted(library)))
    return _library[key]


def changepoints(take, param):
    key = (take, param)
    if key not in _changepoints:
        import json
        _changepoints[key] = json.loads(loso.run(['detect', loso.take_path(take), '--method', 'changepoint',
                                                  '--param', str(param), '--json']))
    return _changepoints[key]


def project_edits(take, det):
    """Edits as a project counts them: its curated cuts are frames, without windows."""
    gt = dict(loso.ground_truth(take))
    gt.pop('cut_windows', None)
    return sum(loso.edits(gt, loso.cut_frames(det)))


def choose(training, workdir, sensitivities):
    if len(training) < 2:
        return ('library', SHIPPED, 'one take: library')
    lib = 0
    cp = {s: 0 for s in sensitivities}
    for t in training:
        others = [u for u in training if u != t]
        lib += project_edits(t, library_proposal(t, others, workdir))
        for s in sensitivities:
            cp[s] += project_edits(t, changepoints(t, s))
    best = SHIPPED
    for s in sensitivities:
        if cp[s] < cp[best]:
            best = s
    method = 'library' if lib <= cp[best] else 'changepoint'
    return (method, best, 'library %d vs change points %d at %.1f' % (lib, cp[best], best))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--folds', choices=('take', 'subject', 'half'), default='subject')
    args = ap.parse_args()
    workdir = tempfile.mkdtemp(prefix='automatic-')
    for name, sens in (('sensitivities 0.3-0.7', SENSITIVITIES), ('the shipped sensitivity (as shipped)', [SHIPPED])):
        rows = []
        for held, library in loso.folds(args.folds, workdir):
            method, param, why = choose(library, workdir, sens)
            for t in held:
                det = library_proposal(t, library, workdir) if method == 'library' else changepoints(t, param)
                vocabulary = None
                s = loso.score_take(t, det, vocabulary)
                s['why'] = '%s %.1f (%s)' % (method, param, why)
                rows.append(s)
        print('== %s, leave one %s out' % (name, args.folds))
        for s in rows:
            print('%-6s %-60s matched %d/%d/%d edits %d (%d/%d/%d)' % (
                s['take'], s['why'], s['matched'], s['detected'], s['true'],
                s['deletes'] + s['inserts'] + s['drags'], s['deletes'], s['inserts'], s['drags']))
        m = sum(s['matched'] for s in rows)
        nd = sum(s['detected'] for s in rows)
        nt = sum(s['true'] for s in rows)
        p, r, f = score_cuts.prf(m, nd, nt)
        e = sum(s['deletes'] + s['inserts'] + s['drags'] for s in rows)
        print('pooled F1 %.3f (%d/%d/%d) edits %d vs %d by hand' % (f, m, nd, nt, e, nt))


if __name__ == '__main__':
    main()
