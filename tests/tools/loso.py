#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Held-out estimates of the library detector through the product's own CLI.

For each fold, a project is curated from the library takes with `project import-truth`, the
held-out take is proposed with `detect --method library --library P --json` (and with
`detect --method changepoint --json` alongside) and scored as docs/EVALUATION.md says: cuts
with tests/tools/score_cuts.py (+-0.5 s, cut windows honoured), edits (delete / insert / drag
of a matched cut more than 0.1 s from its true cut and outside its window), frame labels.

  loso.py [--folds subject|take|half] [--json] [--keep DIR] [--drop | --detectors]

--folds subject (default): leave one performer out (every take of the subject is held out
together, the library is the other subjects' takes). --folds take: leave one take out (the
other takes of its performer stay in the library, as for a project's next take). --folds half:
each take is cut at its true cut nearest its middle (`export --cuts`, as BVH) and each half held
out with the other half and every other take in the library: a performer the library knows,
whose held-out half has exercises the performer's own curated half does not (14_14, 86_09 are
their performer's only takes, so this is the one fold where their own takes are in the library).

Environment: MOCAPCUT_CLI (default build/app/mocapcut-cli), MOCAPCUT_DATA (default tests/data).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import score_cuts  # noqa: E402

CLI = os.environ.get('MOCAPCUT_CLI', os.path.join(HERE, '..', '..', 'build', 'app', 'mocapcut-cli'))
DATA = os.environ.get('MOCAPCUT_DATA', os.path.join(HERE, '..', 'data'))
GT_DIR = os.path.join(DATA, 'groundtruth')
TAKES = {
    '13_29': 'cmu/bvh/13_29.bvh',
    '13_30': 'cmu/bvh/13_30.bvh',
    '14_14': 'cmu/bvh/14_14.bvh',
    '86_09': 'cmu/asf_amc/86_09.amc',
}


def subject(take):
    return take.split('_')[0]


def run(args):
    p = subprocess.run([CLI] + args, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError('mocapcut-cli %s: exit %d\n%s' % (' '.join(args), p.returncode, p.stderr))
    return p.stdout


# 86_09 lives apart: the folder-level evaluations pair groundtruth/*.json with cmu/bvh, and it is ASF/AMC.
GT_FILES = {'86_09': 'subject86/86_09.json'}


HALVES = {}   # half take -> its ground truth (--folds half)


def ground_truth(take):
    if take in HALVES:
        return HALVES[take]
    with open(os.path.join(GT_DIR, GT_FILES.get(take, take + '.json'))) as f:
        return json.load(f)


def take_path(take):
    return TAKES[take] if os.path.isabs(TAKES[take]) else os.path.join(DATA, TAKES[take])


def split_in_halves(take, workdir):
    """The take cut at its true cut nearest its middle, exported as two BVH files; their ground
    truth (frames, segments, cuts and windows shifted to each half) registered in TAKES / HALVES."""
    gt = ground_truth(take)
    cut = min(gt['cuts'], key=lambda c: abs(c - gt['frames'] / 2))
    out = os.path.join(workdir, 'halves')
    run(['export', take_path(take), '--cuts', str(cut), '--out', out, '--template', '{take}_{index}', '--overwrite'])
    names = []
    for k, (lo, hi) in enumerate([(0, cut - 1), (cut, gt['frames'] - 1)], 1):
        name = '%s_%d' % (take, k)   # the exported file's name: import-truth pairs ground truth by it
        h = dict(gt, take=name, frames=hi - lo + 1)
        h['segments'] = [dict(s, start=max(s['start'], lo) - lo, end=min(s['end'], hi) - lo)
                         for s in gt['segments'] if s['end'] >= lo and s['start'] <= hi]
        h['cuts'] = [c - lo for c in gt['cuts'] if lo < c <= hi]
        h['cut_windows'] = [dict(w, cut=w['cut'] - lo, window_first=w['window_first'] - lo, window_last=w['window_last'] - lo)
                            for w in gt.get('cut_windows', []) if lo < w['cut'] <= hi]
        HALVES[name] = h
        TAKES[name] = os.path.join(out, '%s_%d.bvh' % (take, k))
        names.append(name)
    return names


def curate(workdir, library, drop=None):
    """A project holding the library takes, curated from their ground truth (label drop left unlabelled)."""
    gt_dir = os.path.join(workdir, 'gt')
    os.makedirs(gt_dir, exist_ok=True)
    for t in library:
        gt = ground_truth(t)
        gt['segments'] = [s for s in gt['segments'] if s['label'] != drop]  # a gap: an unlabelled clip
        with open(os.path.join(gt_dir, t + '.json'), 'w') as f:
            json.dump(gt, f)
    project = os.path.join(workdir, 'library.mocapcut')
    run(['project', 'new', project, '--force'])
    run(['project', 'add', project, '--no-detect'] + [take_path(t) for t in library])
    run(['project', 'import-truth', project, '--gt-dir', gt_dir])
    return project


def detect(take, method, project=None):
    args = ['detect', take_path(take), '--method', method, '--json']
    if project:
        args += ['--library', project]
    return json.loads(run(args))


def frame_labels_truth(gt):
    labels = [None] * gt['frames']
    for s in gt['segments']:
        for f in range(s['start'], s['end'] + 1):
            if 0 <= f < len(labels):
                labels[f] = s['label']
    return labels


def frame_labels_proposed(det, n):
    labels = [None] * n
    for c in det.get('clips', []):
        for f in range(c['first'], min(n, c['last'] + 1)):
            labels[f] = c.get('label') or None
    return labels


def cut_frames(det):
    return score_cuts.load_frames(det)


def cut_windows(gt):
    """{true cut: (window_first, window_last)} for the cuts the ground truth gives a window."""
    return {w['cut']: (w['window_first'], w['window_last']) for w in gt.get('cut_windows', [])}


def matched_pairs(gt, dets, tol=0.5):
    """The one-to-one nearest-first matching of detections to true cuts (+-tol s, windows
    honoured): {true cut index: detection index}."""
    fps = float(gt['fps'])
    windows = cut_windows(gt)
    pairs = []
    for ci, cut in enumerate(gt['cuts']):
        lo, hi = windows.get(cut, (cut, cut))
        for di, d in enumerate(dets):
            dist = max(lo - d, d - hi, 0)
            if dist <= tol * fps:
                pairs.append((abs(d - cut), dist, ci, di))
    pairs.sort()
    matched, used_d = {}, set()
    for _, _, ci, di in pairs:
        if ci in matched or di in used_d:
            continue
        matched[ci] = di
        used_d.add(di)
    return matched


def edits(gt, dets, tol=0.5, drag_tol=0.1):
    """(deletes, inserts, drags) to turn dets into the true cuts."""
    fps = float(gt['fps'])
    windows = cut_windows(gt)
    matched = matched_pairs(gt, dets, tol)
    drags = 0
    for ci, di in matched.items():
        cut = gt['cuts'][ci]
        lo, hi = windows.get(cut, (cut - drag_tol * fps, cut + drag_tol * fps))
        if not (min(lo, cut - drag_tol * fps) <= dets[di] <= max(hi, cut + drag_tol * fps)):
            drags += 1
    return len(dets) - len(matched), len(gt['cuts']) - len(matched), drags


def score_take(take, det, vocabulary):
    gt = ground_truth(take)
    dets = cut_frames(det)
    m, nd, nt, offsets = score_cuts.match(gt, dets, 0.5)
    d, i, g = edits(gt, dets)
    truth = frame_labels_truth(gt)
    proposed = frame_labels_proposed(det, len(truth))
    # vocabulary None: a detector that proposes no labels (no label counts)
    known = [f for f, l in enumerate(truth) if vocabulary is not None and l is not None and l in vocabulary]
    unknown = [f for f, l in enumerate(truth) if vocabulary is not None and l is not None and l not in vocabulary]
    return {
        'take': take, 'matched': m, 'detected': nd, 'true': nt,
        'deletes': d, 'inserts': i, 'drags': g, 'byHand': nt,
        'knownFrames': len(known), 'knownRight': sum(1 for f in known if proposed[f] == truth[f]),
        'unknownFrames': len(unknown), 'unknownLeft': sum(1 for f in unknown if proposed[f] is None),
        'cuts': dets, 'trueCuts': gt['cuts'],
    }


def folds(kind, workdir=None):
    takes = sorted(t for t in TAKES if t not in HALVES)
    if kind == 'half':
        out = []
        for t in takes:
            a, b = split_in_halves(t, workdir)
            others = [u for u in takes if u != t]
            out += [([a], [b] + others), ([b], [a] + others)]
        return out
    if kind == 'take':
        return [([t], [u for u in takes if u != t]) for t in takes]
    subjects = sorted({subject(t) for t in takes})
    return [([t for t in takes if subject(t) == s], [t for t in takes if subject(t) != s]) for s in subjects]


def vocabulary_of(library):
    return {s['label'] for t in library for s in ground_truth(t)['segments']}


def prf(m, nd, nt):
    p = m / nd if nd else 0.0
    r = m / nt if nt else 0.0
    return p, r, (2 * p * r / (p + r) if p + r else 0.0)


def pooled(rows):
    keys = ('matched', 'detected', 'true', 'deletes', 'inserts', 'drags', 'byHand',
            'knownFrames', 'knownRight', 'unknownFrames', 'unknownLeft')
    return {k: sum(r[k] for r in rows) for k in keys}


def line(name, r):
    p, rc, f = prf(r['matched'], r['detected'], r['true'])
    kn = '%.3f (%d/%d)' % (r['knownRight'] / r['knownFrames'], r['knownRight'], r['knownFrames']) if r['knownFrames'] else '-'
    un = '%.3f (%d/%d)' % (r['unknownLeft'] / r['unknownFrames'], r['unknownLeft'], r['unknownFrames']) if r['unknownFrames'] else '-'
    e = r['deletes'] + r['inserts'] + r['drags']
    return '%-22s P %.3f R %.3f F1 %.3f (%d/%d/%d)  edits %d (%d/%d/%d) vs %d  labels %s  unknown left %s' % (
        name, p, rc, f, r['matched'], r['detected'], r['true'], e, r['deletes'], r['inserts'], r['drags'], r['byHand'], kn, un)


DETECTORS = ('swing', 'pcasvd', 'ppca', 'changepoint')
PARAMS = tuple(round(0.05 * k, 2) for k in range(1, 20))


def detectors_nested(kind):
    """Every detector with its sensitivity chosen inside each fold (best pooled F1 on the
    training takes at +-0.5 s; held-out counts averaged over the tied sensitivities)."""
    takes = sorted(TAKES)
    rows = {}
    for method in DETECTORS:
        scored = {}
        for param in PARAMS:
            out = run(['detect', '--method', method, '--param', str(param), '--jsonl'] + [os.path.join(DATA, TAKES[t]) for t in takes])
            for t, text in zip(takes, out.splitlines()):
                scored[(param, t)] = score_take(t, json.loads(text), None)
        held_rows = []
        for held, train in folds(kind):
            def f1(param):
                r = pooled([scored[(param, t)] for t in train])
                return prf(r['matched'], r['detected'], r['true'])[2]
            best = max(f1(p) for p in PARAMS)
            tied = [p for p in PARAMS if abs(f1(p) - best) < 1e-12]
            for t in held:
                avg = {k: sum(scored[(p, t)][k] for p in tied) / len(tied)
                       for k in ('matched', 'detected', 'true', 'deletes', 'inserts', 'drags', 'byHand')}
                avg.update(take=t, knownFrames=0, knownRight=0, unknownFrames=0, unknownLeft=0, chosen=tied)
                held_rows.append(avg)
        rows[method] = held_rows
    return rows


def line_counts(name, r):
    p, rc, f = prf(r['matched'], r['detected'], r['true'])
    e = r['deletes'] + r['inserts'] + r['drags']
    return '%-26s P %.3f R %.3f F1 %.3f (%.1f/%.1f/%d)  edits %.1f (%.1f/%.1f/%.1f) vs %d' % (
        name, p, rc, f, r['matched'], r['detected'], r['true'], e, r['deletes'], r['inserts'], r['drags'], r['byHand'])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--folds', choices=('subject', 'take', 'half'), default='subject')
    ap.add_argument('--json', action='store_true')
    ap.add_argument('--keep', help='keep the fold projects in this directory')
    ap.add_argument('--drop', action='store_true',
                    help='each label of a held-out take that the library knows left unlabelled in the library in turn: '
                         'the frames of the dropped label are the unknown ones')
    ap.add_argument('--detectors', action='store_true',
                    help='the four detectors without a library, each sensitivity chosen inside the folds')
    args = ap.parse_args()
    if args.detectors and args.folds == 'half':
        ap.error('--detectors leaves out takes or subjects, not halves')
    if args.detectors:
        rows = detectors_nested(args.folds)
        for method, held in rows.items():
            for r in held:
                print(line_counts('%s %s' % (r['take'], method), r), ' chosen', ' '.join(map(str, r['chosen'])))
            for s in sorted({subject(r['take']) for r in held}):
                print(line_counts('subject %s %s' % (s, method), pooled([r for r in held if subject(r['take']) == s])))
            print(line_counts('pooled %s' % method, pooled(held)))
        return
    work = args.keep or tempfile.mkdtemp(prefix='mocapcut-loso-')
    if args.drop:
        rows = []
        for k, (held, library) in enumerate(folds(args.folds, work)):
            vocab = vocabulary_of(library)
            for take in held:
                for label in sorted({s['label'] for s in ground_truth(take)['segments']} & vocab):
                    project = curate(os.path.join(work, 'fold%d-%s-%s' % (k, take, label)), library, drop=label)
                    r = score_take(take, detect(take, 'library', project), vocab - {label})
                    r['dropped'] = label
                    rows.append(r)
                    print(line('%s drop %s' % (take, label), r))
        for s in sorted({subject(r['take']) for r in rows}):
            print(line('subject %s' % s, pooled([r for r in rows if subject(r['take']) == s])))
        print(line('pooled', pooled(rows)))
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
        return
    results = {'library': [], 'changepoint': []}
    for k, (held, library) in enumerate(folds(args.folds, work)):
        project = curate(os.path.join(work, 'fold%d' % k), library)
        vocab = vocabulary_of(library)
        for take in held:
            results['library'].append(score_take(take, detect(take, 'library', project), vocab))
            results['changepoint'].append(score_take(take, detect(take, 'changepoint'), None))
    if args.json:
        print(json.dumps({m: {'takes': rows, 'pooled': pooled(rows)} for m, rows in results.items()}, indent=1))
    else:
        for method, rows in results.items():
            for r in rows:
                print(line('%s %s' % (r['take'], method), r), ' cuts', ' '.join(map(str, r['cuts'])))
        for s in sorted({subject(r['take']) for r in results['library']}):
            for method, rows in results.items():
                print(line('subject %s %s' % (s, method), pooled([r for r in rows if subject(r['take']) == s])))
        for method, rows in results.items():
            print(line('pooled %s' % method, pooled(rows)))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    main()
