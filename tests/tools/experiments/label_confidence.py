#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""How well the library detector's clip confidence tells right labels from wrong ones.

  label_confidence.py [--folds take,subject,half] [--drop]

For each fold of tests/tools/loso.py (a project curated from the library takes, the held-out
take proposed with `detect --method library --library P --json`), every labelled proposed
clip is right when its label is the true label of most of its frames (a clip over frames of an
exercise the library does not know is wrong). Printed per fold kind and pooled: the clips, how
many are right, the mean confidence of the right and the wrong ones, the AUC (the chance that a
right clip has a higher confidence than a wrong one, ties counting half) and the share right
per confidence band. With --drop every label the library knows is also left out of it in turn
(loso.py --drop), so wrong labels on unknown exercises are counted too.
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


def clips_of(take, det):
    truth = loso.frame_labels_truth(loso.ground_truth(take))
    out = []
    for c in det.get('clips', []):
        if not c.get('label'):
            continue
        frames = [truth[f] for f in range(c['first'], min(len(truth), c['last'] + 1))]
        majority = collections.Counter(frames).most_common(1)[0][0] if frames else None
        out.append((c['confidence'], c['label'] == majority, take))
    return out


def runs(kind, drop, work):
    for k, (held, library) in enumerate(loso.folds(kind, work)):
        vocab = loso.vocabulary_of(library)
        for take in held:
            labels = [None]
            if drop:
                labels += sorted({s['label'] for s in loso.ground_truth(take)['segments']} & vocab)
            for label in labels:
                project = loso.curate(os.path.join(work, 'f%s%d-%s-%s' % (kind, k, take, label)), library, drop=label)
                yield clips_of(take, loso.detect(take, 'library', project))


def auc(rows):
    right = [c for c, ok, _ in rows if ok]
    wrong = [c for c, ok, _ in rows if not ok]
    if not right or not wrong:
        return float('nan')
    s = sum((r > w) + 0.5 * (r == w) for r in right for w in wrong)
    return s / (len(right) * len(wrong))


def report(name, rows):
    right = [c for c, ok, _ in rows if ok]
    wrong = [c for c, ok, _ in rows if not ok]
    mean = lambda v: sum(v) / len(v) if v else float('nan')  # noqa: E731
    bands = []
    for lo, hi in ((0.0, 0.5), (0.5, 0.8), (0.8, 0.95), (0.95, 1.01)):
        b = [ok for c, ok, _ in rows if lo <= c < hi]
        bands.append('[%.2f,%.2f) %d/%d' % (lo, min(hi, 1.0), sum(b), len(b)))
    print('%-10s clips %3d right %3d  mean conf right %.3f wrong %.3f  AUC %.3f  %s' % (
        name, len(rows), len(right), mean(right), mean(wrong), auc(rows), '  '.join(bands)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--folds', default='take,subject,half')
    ap.add_argument('--drop', action='store_true')
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix='mocapcut-conf-')
    everything = []
    for kind in args.folds.split(','):
        rows = [c for run in runs(kind, args.drop, work) for c in run]
        report(kind, rows)
        everything += rows
    for s in sorted({loso.subject(t) for _, _, t in everything}):
        report('subject ' + s, [r for r in everything if loso.subject(r[2]) == s])
    report('pooled', everything)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    main()
