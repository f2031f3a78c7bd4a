#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared pieces of the library-detector reference implementation (numpy only).

- features():        the 8 bone angles per frame from `mocapcut-cli features --csv`, cached (.npz)
- ground truth, scoring (score_cuts.match, the product's protocol) and edit counts
- changepoint():     numpy port of core/analysis/changepointdetector.cpp (speed features,
                     median bandwidth, box-filtered kernel embeddings, exact penalised DP),
                     with the old 2,048-sample cap (mode='capped') or the long-take fix
                     (mode='windows': full 10 Hz rate, overlapping 2,048-sample windows)
- concatenate():     long takes made of annotated takes (T-pose rows dropped, cuts where the
                     label changes), at the feature level
"""
import importlib.util
import json
import os
import subprocess

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ.get('MOCAPCUT_CLI', os.path.join(HERE, '..', '..', '..', 'build', 'app', 'mocapcut-cli'))
DATA = os.environ.get('MOCAPCUT_DATA', os.path.join(HERE, '..', '..', 'data'))
GT_DIR = os.path.join(DATA, 'groundtruth')
TAKE_DIR = os.path.join(DATA, 'cmu', 'bvh')
CACHE = os.environ.get('MOCAPCUT_CACHE', '/tmp/mocapcut-libraryref-cache')
ANNOTATED = ('13_29', '13_30', '14_14')   # 13_31 / 14_20 have no labels on purpose: never annotate them

_spec = importlib.util.spec_from_file_location('score_cuts', os.path.join(HERE, '..', 'score_cuts.py'))
score_cuts = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(score_cuts)


# ----------------------------------------------------------------------------- data

def features(take):
    """(angles in radians, frames x 8, frame time in s) for take name; cached as .npz.
    From `mocapcut-cli features --csv` (frame, 8 bone angles in degrees, Q, filtered Q; this
    build has no --json for this verb) and the BVH header's Frame Time."""
    os.makedirs(CACHE, exist_ok=True)
    path = os.path.join(CACHE, take + '.npz')
    if not os.path.exists(path):
        bvh = os.path.join(TAKE_DIR, take + '.bvh')
        out = subprocess.run([CLI, 'features', '--csv', bvh], check=True, capture_output=True, text=True).stdout
        rows = [line.split(',') for line in out.splitlines()[1:] if line]
        th = np.radians(np.array([[float(v) for v in r[1:9]] for r in rows]))
        ft = None
        with open(bvh) as f:
            for line in f:
                if line.strip().startswith('Frame Time:'):
                    ft = float(line.split(':')[1])
                    break
        np.savez(path, th=th, ft=ft)
    z = np.load(path)
    return z['th'], float(z['ft'])


def ground_truth(take):
    with open(os.path.join(GT_DIR, take + '.json')) as f:
        return json.load(f)


def frame_labels(gt, n):
    """Label per frame (None where unlabelled, e.g. the T-pose frame 0)."""
    lab = [None] * n
    for s in gt['segments']:
        for f in range(s['start'], min(n, s['end'] + 1)):
            lab[f] = s['label']
    return lab


# ----------------------------------------------------------------------------- scoring

def score(gt, cuts, tol):
    """(matched, detected, true, offsets in s) by the product's protocol."""
    return score_cuts.match(gt, sorted(set(int(c) for c in cuts)), tol)


def edits(gt, cuts, tol=0.5, drag_tol=0.1):
    """Edits to turn the proposals into the truth (docs/EVALUATION.md): unmatched proposal =
    delete, unmatched true cut = insert, matched further than drag_tol = drag."""
    m, nd, nt, offs = score(gt, cuts, tol)
    drags = sum(1 for o in offs if o > drag_tol + 1e-9)
    return {'deletes': nd - m, 'inserts': nt - m, 'drags': drags, 'total': nd - m + nt - m + drags}


def prf(m, nd, nt):
    return score_cuts.prf(m, nd, nt)


# ----------------------------------------------------------------------------- samples

def block_means(th, frame_time, rate_hz=10.0, first=1, step=None):
    """Samples at ~rate_hz: mean of each block of `step` frames from `first` (last block partial).
    Sample j covers frames first + j*step .. first + (j+1)*step - 1."""
    if step is None:
        step = max(1, int(round(1.0 / (rate_hz * frame_time))))
    n = len(th) - first
    m = (n + step - 1) // step
    pad = m * step - n
    x = th[first:]
    if pad:
        x = np.vstack([x, np.repeat(x[-1:], pad, 0)])
    blocks = x.reshape(m, step, -1)
    counts = np.full(m, step, float)
    counts[-1] = step - pad
    s = blocks.sum(1)
    if pad:
        s[-1] -= pad * x[-1]
    return s / counts[:, None], step


def speed_features(x, ts, velocity_seconds=0.3):
    """8 angles + velocity_seconds x |d angle / dt| (central differences, one-sided at the ends)."""
    v = np.gradient(x, axis=0) / ts if len(x) > 1 else np.zeros_like(x)
    return np.hstack([x, velocity_seconds * np.abs(v)])


# ----------------------------------------------------------------------------- change points

def box(K, h):
    """B K B^T with B the +-h box filter truncated at the edges (as filterRows/filterColumns)."""
    if h <= 0:
        return K
    m = len(K)
    c = np.vstack([np.zeros(m), K.cumsum(0)])
    lo, hi = np.maximum(np.arange(m) - h, 0), np.minimum(np.arange(m) + h + 1, m)
    T = (c[hi] - c[lo]) / (hi - lo)[:, None]
    c = np.hstack([np.zeros((m, 1)), T.cumsum(1)])
    return (c[:, hi] - c[:, lo]) / (hi - lo)[None, :]


def sq_dists(a, b):
    d = (a * a).sum(1)[:, None] + (b * b).sum(1)[None, :] - 2 * a @ b.T
    return np.maximum(d, 0)


def median_sq_dist(f, max_samples=2048):
    """Median pairwise squared distance; over every pair when m <= max_samples, else over all
    pairs of an evenly strided subset of <= max_samples samples (deterministic)."""
    if len(f) > max_samples:
        f = f[np.linspace(0, len(f) - 1, max_samples).round().astype(int)]
    d2 = sq_dists(f, f)
    return float(np.median(d2[np.triu_indices(len(f), 1)]))


def segment(G, ts, penalty, min_len):
    """Exact penalised kernel segmentation (the DP of changepointdetector.cpp). Cut samples."""
    m = len(G)
    P = np.zeros((m + 1, m + 1))
    P[1:, 1:] = G.cumsum(0).cumsum(1)
    D = np.concatenate([[0], np.diag(G).cumsum()])
    F = np.full(m + 1, np.inf)
    F[0] = -penalty
    arg = np.zeros(m + 1, int)
    for b in range(min_len, m + 1):
        a = np.concatenate([[0], np.arange(min_len, b - min_len + 1)])
        S = P[b, b] - P[a, b] - P[b, a] + P[a, a]
        cost = F[a] + ts * (D[b] - D[a] - S / (b - a)) + penalty
        k = np.argmin(cost)
        F[b], arg[b] = cost[k], a[k]
    cuts, b = [], m
    while b > 0:
        b = arg[b]
        if b > 0:
            cuts.append(b)
    return sorted(cuts)


def _cp_samples(f, ts, inv_median, window_s, penalty, min_s):
    K = np.exp(-sq_dists(f, f) * inv_median)
    G = box(K, int(round(window_s / ts)) // 2)
    return segment(G, ts, penalty, max(1, int(round(min_s / ts))))


def changepoint(th, frame_time, penalty=0.35, window_s=2.5, min_s=1.5, velocity_seconds=0.3,
                rate_hz=10.0, max_samples=2048, mode='windows', overlap=512, first=1):
    """Cut frames of the change-point detector.

    mode 'capped': as shipped, a take longer than max_samples samples is analysed at a lower
    rate (step grows so m <= max_samples).
    mode 'windows': the long-take fix. Always 10 Hz; a take of m > max_samples samples is cut in
    windows of W = max_samples samples starting every W - overlap samples; each window is
    segmented exactly, and a window owns the cuts in its core [start + overlap/2, end - overlap/2)
    (the first from 0, the last to the end). The Gaussian bandwidth is the take's median
    squared distance (over a strided subset of <= max_samples samples when longer), so every
    window uses the same kernel. Identical to 'capped' when m <= max_samples.
    """
    step = max(1, int(round(1.0 / (rate_hz * frame_time))))
    frames = len(th) - first
    if mode == 'capped' and (frames + step - 1) // step > max_samples:
        step = (frames + max_samples - 1) // max_samples
    x, step = block_means(th, frame_time, first=first, step=step)
    ts = step * frame_time
    f = speed_features(x, ts, velocity_seconds)
    m = len(f)
    med = median_sq_dist(f, max_samples)
    if not med > 1e-12:
        return []
    inv = 1.0 / med
    if m <= max_samples:
        cuts = _cp_samples(f, ts, inv, window_s, penalty, min_s)
    else:
        W, hop = max_samples, max_samples - overlap
        starts = list(range(0, m - W, hop)) + [m - W]
        cuts = []
        for k, s in enumerate(starts):
            lo = 0 if k == 0 else s + overlap // 2
            hi = m if k == len(starts) - 1 else s + W - overlap // 2
            if k == len(starts) - 1 and len(starts) > 1:
                lo = max(lo, starts[k - 1] + W - overlap // 2)
            cw = [s + c for c in _cp_samples(f[s:s + W], ts, inv, window_s, penalty, min_s)]
            cuts += [c for c in cw if lo <= c < hi]
    return [first + c * step for c in cuts]


# ----------------------------------------------------------------------------- long takes

def concatenate(parts, extra=None):
    """Join takes (names) in order at the feature level: each contributes frames 1.. (no T-pose
    row); one T-pose row (frame 0 of the first) kept on top. Returns (th, frame_time, gt) with the
    ground truth's segments and cuts where the label changes (also across joins).
    extra(take) -> per-frame features: then returns (th, frame_time, gt, extra rows joined alike)."""
    th0, ft = features(parts[0])
    rows, segs, pos = [th0[:1]], [], 1
    xrows = [extra(parts[0])[:1]] if extra else None
    for p in parts:
        th, f2 = features(p)
        assert abs(f2 - ft) < 1e-9
        g = ground_truth(p)
        rows.append(th[1:])
        if extra:
            xrows.append(extra(p)[1:])
        for s in g['segments']:
            a, b = pos + s['start'] - 1, pos + s['end'] - 1
            if segs and segs[-1]['label'] == s['label'] and segs[-1]['end'] == a - 1:
                segs[-1]['end'] = b
            else:
                segs.append({'start': a, 'end': b, 'label': s['label']})
        pos += len(th) - 1
    th = np.vstack(rows)
    gt = {'take': '+'.join(parts), 'fps': round(1.0 / ft), 'frames': len(th), 'segments': segs,
          'cuts': [s['start'] for s in segs[1:]]}
    if extra:
        return th, ft, gt, np.vstack(xrows)
    return th, ft, gt


def concatenation_parts(takes, minutes, frame_time=1.0 / 120):
    """Whole takes in a fixed rotating order (the cyclic shifts of `takes`: 13_29 13_30 14_14,
    13_30 14_14 13_29, ...), as many as make the length nearest to `minutes`."""
    lengths = {t: len(features(t)[0]) - 1 for t in takes}
    seq = []
    r = 0
    while sum(lengths[t] for t in seq) * frame_time < minutes * 60 + 60:
        seq += list(takes[r % len(takes):]) + list(takes[:r % len(takes)])
        r += 1
    best, total = 1, 0
    for k, t in enumerate(seq, 1):
        total += lengths[t]
        if abs(total * frame_time - minutes * 60) < abs(sum(lengths[u] for u in seq[:best]) * frame_time - minutes * 60):
            best = k
    return seq[:best]
