#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Where the edits from the library detector's proposals come from, per take and kind.

  edit_sources.py [--folds take|subject]

For each fold of tests/tools/loso.py (a project curated from the library takes, the held-out
take proposed with `detect --method library --library P --json`, and the change points with
`detect --method changepoint --json`), every edit the protocol of docs/EVALUATION.md counts is
listed with its cause:

- moved:    a proposed cut matched (+-0.5 s, windows honoured) but more than 0.1 s from its
            true cut and outside its window: one drag; its signed offset is printed.
- deleted:  a proposed cut that matches nothing; printed with the nearest true cut, so a late
            change point (a true cut 0.5-1.5 s away that is itself inserted) is told apart
            from a cut inside one exercise.
- inserted: a true cut nothing matched; printed with the nearest proposed cut.
- labels:   per proposed clip, the label against the true label of most of its frames:
            accepted, changed (a known label on the wrong exercise), added (left unlabelled
            though the library knows the exercise) or rightly left unlabelled (an exercise
            the library does not know).

Each proposed cut is also tagged with where it comes from: a change point of the shipped
detector (`cp`) or the library's own (split step, `lib`).
"""
import argparse
import collections
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
import loso  # noqa: E402


def edits_of(take, det, changepoints, vocabulary):
    gt = loso.ground_truth(take)
    fps = float(gt['fps'])
    dets = loso.cut_frames(det)
    pairs, windows = loso.matched_pairs(gt, dets), loso.cut_windows(gt)
    rows = []
    src = lambda d: 'cp' if d in changepoints else 'lib'  # noqa: E731
    for ci, cut in enumerate(gt['cuts']):
        lo, hi = windows.get(cut, (cut - 0.1 * fps, cut + 0.1 * fps))
        lo, hi = min(lo, cut - 0.1 * fps), max(hi, cut + 0.1 * fps)
        if ci in pairs:
            d = dets[pairs[ci]]
            if not lo <= d <= hi:
                rows.append(('moved', '%d -> %d (%s, %+.2f s)' % (d, cut, src(d), (d - cut) / fps)))
        else:
            near = min(dets, key=lambda d: abs(d - cut)) if dets else None
            rows.append(('inserted', '%d (nearest proposed %s, %+.2f s)' % (
                cut, near, (near - cut) / fps if near is not None else float('nan'))))
    used = set(pairs.values())
    for di, d in enumerate(dets):
        if di not in used:
            near = min(gt['cuts'], key=lambda c: abs(d - c))
            rows.append(('deleted', '%d (%s; nearest true cut %d, %+.2f s)' % (d, src(d), near, (d - near) / fps)))
    truth = loso.frame_labels_truth(gt)
    for c in det.get('clips', []):
        frames = [truth[f] for f in range(c['first'], min(len(truth), c['last'] + 1))]
        if not frames:
            continue
        majority = collections.Counter(frames).most_common(1)[0][0]
        label = c.get('label') or None
        if label is None:
            kind = 'label added' if majority in vocabulary else None
        else:
            kind = None if label == majority else 'label changed'
        if kind:
            rows.append((kind, '%d-%d proposed %s, true %s' % (c['first'], c['last'], label, majority)))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--folds', choices=('subject', 'take'), default='take')
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix='mocapcut-edits-')
    totals = collections.Counter()
    for k, (held, library) in enumerate(loso.folds(args.folds)):
        project = loso.curate(os.path.join(work, 'fold%d' % k), library)
        vocabulary = loso.vocabulary_of(library)
        for take in held:
            det = loso.detect(take, 'library', project)
            cps = set(loso.cut_frames(loso.detect(take, 'changepoint')))
            rows = edits_of(take, det, cps, vocabulary)
            counts = collections.Counter(kind for kind, _ in rows)
            totals.update(counts)
            print('%s (library %s): %s' % (take, ' '.join(library),
                                            ', '.join('%s %d' % kv for kv in sorted(counts.items())) or 'no edits'))
            for kind, text in rows:
                print('  %-13s %s' % (kind, text))
    print('total: ' + ', '.join('%s %d' % kv for kv in sorted(totals.items())))
    shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    main()
