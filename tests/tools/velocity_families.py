#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Held-out comparison of the change-point detector's velocity features (docs/EVALUATION.md).

Re-implements the change-point detector of core/analysis/changepointdetector.cpp in numpy
(same 10 Hz block means, Gaussian kernel with the median bandwidth, box-filtered kernel
embeddings, exact penalised dynamic programme) so that whole settings grids can be scored
quickly, on the 8 bone angles that `mocapcut-cli features --csv` prints. For each velocity
variant it runs the 512-setting grid of `mocapcut-cli evaluate --cross-validate
--settings-grid` and prints leave-one-take-out P/R/F1 (ties averaged), per variant and with
the variant chosen inside each fold. The "speed" row equals the C++ settings-grid column.

Usage: velocity_families.py MOCAPCUT_CLI GT_DIR TAKE_DIR     (needs python3-numpy; ~1 min)
"""
import importlib.util
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location('score_cuts', os.path.join(HERE, 'score_cuts.py'))
score_cuts = importlib.util.module_from_spec(spec)
spec.loader.exec_module(score_cuts)
# The kernel box filter and the exact penalised DP: the reference implementation's.
sys.path.insert(0, os.path.join(HERE, 'libraryref'))
from mocaplib import box, segment  # noqa: E402


def angles(cli, take):
    out = subprocess.run([cli, 'features', '--csv', take], check=True, capture_output=True, text=True).stdout
    rows = [line.split(',') for line in out.splitlines()[1:] if line]
    return np.radians(np.array([[float(v) for v in r[1:9]] for r in rows]))


def features(th, frame_time, kind, weight, first=1):
    """10 Hz block means after the T-pose frame, plus weight x (signed or absolute) velocity."""
    step = max(1, int(round(1 / (10.0 * frame_time))))
    ts = step * frame_time
    m = (len(th) - first + step - 1) // step
    x = np.array([th[first + j * step: min(len(th), first + (j + 1) * step)].mean(0) for j in range(m)])
    v = np.gradient(x, axis=0) / ts
    if kind == 'signed velocity':
        f = np.hstack([x, weight * v])
    elif kind == 'speed':
        f = np.hstack([x, weight * np.abs(v)])
    elif kind == 'velocity and speed':
        f = np.hstack([x, weight * v, weight * np.abs(v)])
    else:  # speed box-averaged over 0.5 s
        h = int(round(0.25 / ts))
        k = np.ones(2 * h + 1) / (2 * h + 1)
        a = np.array([np.convolve(np.abs(v)[:, j], k, mode='same') for j in range(v.shape[1])]).T
        f = np.hstack([x, weight * a])
    return f, step, ts, first


def grid(kind, takes, truths):
    rows = []
    for weight in (0.0, 0.15, 0.3, 0.6):
        for window in (1.5, 2.0, 2.5, 3.0):
            for scales in (1, 3):
                kernels = {}
                for name, (th, frame_time) in takes.items():
                    f, step, ts, first = features(th, frame_time, kind, weight)
                    d2 = ((f[:, None] - f[None]) ** 2).sum(-1)
                    K = np.exp(-d2 / np.median(d2[np.triu_indices(len(f), 1)]))
                    windows = [window] if scales == 1 else [window / 2, window, 2 * window]
                    G = sum(box(K, int(round(w / ts)) // 2) for w in windows) / len(windows)
                    kernels[name] = (G, step, ts, first)
                for penalty in np.arange(0.15, 0.51, 0.05):
                    for min_clip in (1.0, 1.5):
                        per = {}
                        for name, (G, step, ts, first) in kernels.items():
                            cuts = [first + c * step for c in segment(G, ts, penalty, int(round(min_clip / ts)))]
                            m, nd, _, _ = score_cuts.match(truths[name], cuts, 0.5)
                            per[name] = (m, nd)
                        rows.append(per)
    return rows


def leave_one_take_out(rows, truths):
    names = sorted(truths)
    true = {t: len(truths[t]['cuts']) for t in names}
    matched = detected = 0.0
    for held in names:
        train = [t for t in names if t != held]
        f1 = [2 * sum(r[t][0] for t in train) / (sum(r[t][1] for t in train) + sum(true[t] for t in train)) for r in rows]
        best = [r for r, f in zip(rows, f1) if f == max(f1)]
        matched += sum(r[held][0] for r in best) / len(best)
        detected += sum(r[held][1] for r in best) / len(best)
    total = sum(true.values())
    return matched / detected, matched / total, 2 * matched / (detected + total)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    cli, gt_dir, take_dir = sys.argv[1:]
    truths, takes = {}, {}
    for name in sorted(os.listdir(gt_dir)):
        if name.endswith('.json'):
            gt = json.load(open(os.path.join(gt_dir, name)))
            truths[gt['take']] = gt
            takes[gt['take']] = (angles(cli, os.path.join(take_dir, gt['take'] + '.bvh')), 1.0 / gt['fps'])
    union = []
    for kind in ('signed velocity', 'speed', 'velocity and speed', 'speed smoothed over 0.5 s'):
        rows = grid(kind, takes, truths)
        union += rows
        p, r, f = leave_one_take_out(rows, truths)
        print(f'{kind:28s} {len(rows)} settings: held out P {p:.3f} R {r:.3f} F1 {f:.3f}', flush=True)
        if kind == 'speed':
            p, r, f = leave_one_take_out(union, truths)
            print(f'{"variant chosen per fold":28s} {len(union)} settings (signed velocity or speed): P {p:.3f} R {r:.3f} F1 {f:.3f}', flush=True)
    p, r, f = leave_one_take_out(union, truths)
    print(f'{"variant chosen per fold":28s} {len(union)} settings (all four): P {p:.3f} R {r:.3f} F1 {f:.3f}')


if __name__ == '__main__':
    main()
