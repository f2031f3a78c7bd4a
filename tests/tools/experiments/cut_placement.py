#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Three ways to place the proposed cuts closer to the curated ones, measured held out.

  cut_placement.py convention    # a cut shift learned from the curated takes, edit-aware
  cut_placement.py refine        # each change point re-placed on a shorter-window kernel
  cut_placement.py sensitivity   # the change-point sensitivity chosen by fewest edits

The library detector's cuts are the shipped change points (its split step adds none on these
folds), so each variant is simulated on the change points of the numpy port
(tests/tools/libraryref/mocaplib.py, which gives the C++ detector's cuts frame for frame: the
script checks it against `mocapcut-cli detect --method changepoint --json` and stops if not) and
scored with tests/tools/loso.py's protocol (+-0.5 s, windows honoured; an edit is a delete, an
insert, or a drag of a matched cut more than 0.1 s from its true cut and outside its window).
Every setting a variant has is chosen inside the fold, on the library takes only; each prints
leave one take out and leave one subject out, per take, per subject and pooled.

convention: the shift d (multiples of 0.1 s within +-0.5 s) that minimises the edits of the
library takes' own change points shifted by d against their curated cuts; no shift unless it
saves at least --margin edits there (shrinking towards none), the smallest |d| on a tie. From the
curated takes of the held-out take's performer (--group own) or from every curated take (all).

refine: each change point moved, within +-R samples (0.1 s each) and between its neighbours,
to the position that minimises the kernel cost of its two clips with a box window of W seconds
(W = 0: the raw kernel). W x R over {0, 0.5, 1, 1.5} x {3, 5}, each combination alone, then
both chosen by fewest edits on the library takes (nested; "none" among the choices).

sensitivity: the change-point sensitivity (0.3-0.7, in steps of 0.05) that
needs the fewest edits on the library takes; held-out counts averaged over tied values.

Needs python3-numpy; MOCAPCUT_CLI as for loso.py.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'libraryref'))
import loso  # noqa: E402
import mocaplib as ml  # noqa: E402
import score_cuts  # noqa: E402

TAKES = sorted(loso.TAKES)
FRAME_TIME = 1.0 / 120  # every annotated take is 120 fps
_cache = {}


def first_frame(take):
    """The cgspeed BVH conversions start with a T-pose row, which every detector skips."""
    return 1 if loso.TAKES[take].endswith('.bvh') else 0


def kernel(take):
    """(raw Gaussian kernel of the speed features at 10 Hz, sample time, frames per sample)."""
    if take not in _cache:
        out = subprocess.run([loso.CLI, 'features', '--csv', os.path.join(loso.DATA, loso.TAKES[take])],
                             check=True, capture_output=True, text=True).stdout
        rows = [line.split(',') for line in out.splitlines()[1:] if line]
        th = np.radians(np.array([[float(v) for v in r[1:9]] for r in rows]))
        x, step = ml.block_means(th, FRAME_TIME, first=first_frame(take))
        ts = step * FRAME_TIME
        f = ml.speed_features(x, ts, 0.3)
        _cache[take] = (np.exp(-ml.sq_dists(f, f) / ml.median_sq_dist(f)), ts, step)
    return _cache[take]


def window(K, ts, seconds):
    return ml.box(K, int(round(seconds / ts)) // 2) if seconds > 0 else K


def change_points(take, param=0.5):
    """Cut samples of the shipped change-point detector at a sensitivity (0.5 = shipped)."""
    key = (take, param)
    if key not in _cache:
        K, ts, _ = kernel(take)
        _cache[key] = ml.segment(window(K, ts, 2.5), ts, 0.35 * 16 ** (0.5 - param), int(round(1.5 / ts)))
    return _cache[key]


def frames(take, samples):
    _, _, step = kernel(take)
    return [first_frame(take) + s * step for s in samples]


def check_port():
    for t in TAKES:
        cli = loso.cut_frames(loso.detect(t, 'changepoint'))
        if frames(t, change_points(t)) != cli:
            sys.exit('the numpy change points of %s differ from the CLI: %s vs %s' % (t, frames(t, change_points(t)), cli))


def score(take, cut_frames):
    gt = loso.ground_truth(take)
    d, i, g = loso.edits(gt, cut_frames)
    return {'matched': score_cuts.match(gt, cut_frames, 0.5)[0], 'detected': len(cut_frames), 'true': len(gt['cuts']),
            'deletes': d, 'inserts': i, 'drags': g}


def edits(s):
    return s['deletes'] + s['inserts'] + s['drags']


def report(name, rows):
    """rows: {take: score dict}. Per take, per subject, pooled."""
    def fmt(s):
        p, r, f = loso.prf(s['matched'], s['detected'], s['true'])
        return 'F1 %.3f (%.1f/%.1f/%d) edits %.1f (%.1f/%.1f/%.1f)' % (
            f, s['matched'], s['detected'], s['true'], edits(s), s['deletes'], s['inserts'], s['drags'])

    def add(rs):
        return {k: sum(r[k] for r in rs) for k in ('matched', 'detected', 'true', 'deletes', 'inserts', 'drags')}
    print(name)
    for t in TAKES:
        print('  %-11s %s%s' % (t, fmt(rows[t]), '  ' + rows[t]['note'] if 'note' in rows[t] else ''))
    for s in sorted({loso.subject(t) for t in TAKES}):
        print('  subject %-3s %s' % (s, fmt(add([rows[t] for t in TAKES if loso.subject(t) == s]))))
    print('  pooled      %s' % fmt(add(list(rows.values()))))


def averaged(scores):
    return {k: sum(s[k] for s in scores) / len(scores) for k in scores[0]}


# ----------------------------------------------------------------------------- convention

SHIFTS = [12 * k for k in range(-5, 6)]  # frames at 120 fps: -0.5 .. +0.5 s


def chosen_shift(library, margin):
    total = {d: sum(edits(score(t, [c + d for c in frames(t, change_points(t))])) for t in library) for d in SHIFTS}
    if not library or total[0] - min(total.values()) < margin:
        return 0
    return min((d for d in SHIFTS if total[d] == min(total.values())), key=abs)


def convention(args):
    for kind in ('take', 'subject'):
        rows = {}
        for held, library in loso.folds(kind):
            for t in held:
                lib = [u for u in library if loso.subject(u) == loso.subject(t)] if args.group == 'own' else library
                d = chosen_shift(lib, args.margin)
                rows[t] = score(t, [c + d for c in frames(t, change_points(t))])
                rows[t]['note'] = 'shift %+.1f s' % (d * FRAME_TIME)
        report('convention (%s curated takes, margin %d), leave one %s out' % (args.group, args.margin, kind), rows)
    rows = {t: dict(score(t, frames(t, change_points(t))), note='') for t in TAKES}
    report('change points, no shift', rows)


# ----------------------------------------------------------------------------- refinement

def clip_cost(G, a, b):
    block = G[a:b, a:b]
    return np.trace(block) - block.sum() / (b - a)


def refined(take, seconds, radius):
    K, ts, _ = kernel(take)
    G = window(K, ts, seconds)
    cuts = change_points(take)
    edges = [0] + cuts + [len(K)]
    out = []
    for k in range(1, len(edges) - 1):
        a, c, b = edges[k - 1], edges[k], edges[k + 1]
        candidates = range(max(a + 1, c - radius), min(b - 1, c + radius) + 1)
        out.append(min(candidates, key=lambda x: (clip_cost(G, a, x) + clip_cost(G, x, b), abs(x - c))))
    return frames(take, out)


def refine(args):
    grid = [(w, r) for w in (0.0, 0.5, 1.0, 1.5) for r in (3, 5)]
    scored = {(w, r, t): score(t, refined(t, w, r)) for w, r in grid for t in TAKES}
    for t in TAKES:
        scored[(None, None, t)] = score(t, frames(t, change_points(t)))
    for w, r in grid:
        report('refine, window %.1f s, radius %d samples (no choice)' % (w, r), {t: scored[(w, r, t)] for t in TAKES})
    choices = grid + [(None, None)]
    for kind in ('take', 'subject'):
        rows = {}
        for held, library in loso.folds(kind):
            total = {c: sum(edits(scored[c + (u,)]) for u in library) for c in choices}
            tied = [c for c in choices if total[c] == min(total.values())]
            for t in held:
                rows[t] = averaged([scored[c + (t,)] for c in tied])
                rows[t]['note'] = 'chosen ' + ' '.join('none' if c[0] is None else '%.1f/%d' % c for c in tied)
        report('refine, window and radius chosen by fewest edits on the library takes, leave one %s out' % kind, rows)


# ----------------------------------------------------------------------------- sensitivity

def sensitivity(args):
    params = [0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7]
    scored = {(p, t): score(t, frames(t, change_points(t, p))) for p in params for t in TAKES}
    for kind in ('take', 'subject'):
        rows = {}
        for held, library in loso.folds(kind):
            total = {p: sum(edits(scored[(p, u)]) for u in library) for p in params}
            tied = [p for p in params if total[p] == min(total.values())]
            for t in held:
                rows[t] = averaged([scored[(p, t)] for p in tied])
                rows[t]['note'] = 'chosen ' + ' '.join('%.2f' % p for p in tied)
        report('sensitivity chosen by fewest edits on the library takes, leave one %s out' % kind, rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest='what', required=True)
    c = sub.add_parser('convention')
    c.add_argument('--group', choices=('own', 'all'), default='all')
    c.add_argument('--margin', type=int, default=1)
    sub.add_parser('refine')
    sub.add_parser('sensitivity')
    args = ap.parse_args()
    check_port()
    {'convention': convention, 'refine': refine, 'sensitivity': sensitivity}[args.what](args)


if __name__ == '__main__':
    main()
