#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The `library` detector, reference implementation (numpy).

From curated takes (confirmed cuts + labelled clips) it proposes, for a new take, cut candidates
and a label with a confidence for each proposed clip (None = unknown). docs/EVALUATION.md
describes the algorithm; the steps are marked [1]..[8] below.

    det = LibraryDetector([(angles, frame_time, gt, rec, lengths), ...])   # the curated takes
    out = det.propose(angles, frame_time, rec, lengths)                      # a new take
    out['cuts'], out['clips'] = [frame], [{'first', 'last', 'label', 'confidence'}]

angles: frames x 8 bone angles (radians, what `mocapcut-cli features` prints), used by the
change-point part; rec: frames x D recognition features (fk.directions: the 8 limb bones as unit
vectors in the pelvis frame, D = 24; the angles work too, worse). gt: {'cuts', 'segments' with
'start', 'end', 'label'} in BVH frames (frame 0 = T-pose, never labelled). lengths: the rest-pose
bone lengths (fk.rest_lengths), who performed the take: the label distances [3] and the cut
convention [7] depend on which library takes are of the take's own performer.
"""
import math

import numpy as np

import mocaplib as ml

# Settings: docs/EVALUATION.md lists each with how it was chosen.
RATE_HZ = 10.0          # analysis rate (as the change-point detector and the similarity search)
QUERY_SECONDS = 2.5     # query window = the change-point embedding window (one slow cycle)
VELOCITY_WEIGHT = 0.7   # as SequencePreparer (similarity search); not tuned here
ACCEPT_FACTOR = 2.0     # unknown when a clip matches > 2 x the take's typical best distance
USE_OFFSET = False      # [7] True: shift cuts by the performer's (shrunk) cut convention, a research option (the C++ does not shift: it lost true cuts)
NEIGHBOURS = 'differ'   # 'merge': neighbours with the same known label become one clip (the cut
                        # is dropped); 'differ': neighbours may not share a known label
CP_PENALTY = 0.35       # the change-point detector's penalty (its shipped default)
SCALE_FLOOR, VEL_FLOOR = 0.05, 0.01   # as SequencePreparer::statistics
# Fast path (what the C++ must do for a 10-min take against a 1-h library in 2 s): query windows
# every HOP samples, DTW only against the stretches around the TOP_K library windows nearest by
# window mean. FAST = False is the exact computation (every window, every library sample).
FAST = False
HOP = 5                 # 0.5 s = the protocol tolerance
SEPARATION_WINDOWS = 256  # own windows the separation is measured on (bounds its cost)
TOP_K = 2               # per label and performer group (own performer's takes / the others')
DISTINCT = 0.95        # a clip keeps its label when its distance to it <= 0.95 x to any other
SPLIT_RATIO = 0.5       # [5] split candidates: the change points at this share of the penalty
SAME_PERFORMER = 0.01   # [3] [7] same performer: every rest bone length within 1 %
MIN_CLIP_SAMPLES = 15   # the change-point detector's minimum clip (1.5 s at 10 Hz)


def sample_labels(gt, first, step, m, n_frames, drop=()):
    """Label of each sample (the label of its middle frame); None where unlabelled or dropped."""
    fl = ml.frame_labels(gt, n_frames)
    out = []
    for j in range(m):
        lab = fl[min(n_frames - 1, first + j * step + step // 2)]
        out.append(None if lab in drop else lab)
    return out


class Standardiser:
    """[2] Library-wide mean / deviation per dimension and rms of the sample-to-sample change
    (as SequencePreparer::statistics); features = standardised values + w x standardised
    central-difference velocity."""

    def __init__(self, xs):
        allx = np.vstack(xs)
        self.mean = allx.mean(0)
        self.scale = 1.0 / np.maximum(allx.std(0), SCALE_FLOOR)
        dif = np.vstack([np.diff(x, axis=0) for x in xs if len(x) > 1])
        self.vscale = 1.0 / np.maximum(np.sqrt((dif ** 2).mean(0)), VEL_FLOOR)

    def __call__(self, x):
        v = np.gradient(x, axis=0) if len(x) > 1 else np.zeros_like(x)
        return np.hstack([(x - self.mean) * self.scale, VELOCITY_WEIGHT * v * self.vscale])


def subsequence_dtw(D, starts, n, chunk=512):
    """Batched subsequence DTW with the step pattern of core/retrieval/subsequencedtw.cpp, for
    the queries = rows starts[q] .. starts[q] + n - 1 of the cost matrix D (query samples x
    library samples). Returns (cost, start), each len(starts) x M: the best alignment ending at
    library sample j, its mean cost per query sample, and its first library sample."""
    Q, M = len(starts), D.shape[1]
    cost = np.empty((Q, M))
    begin = np.empty((Q, M), dtype=np.int64)
    inf = np.inf
    for c0 in range(0, Q, chunk):
        st = np.asarray(starts[c0:c0 + chunk])
        q = len(st)
        ca = D[st].copy()                                   # state "arrived by advancing"
        sa = np.broadcast_to(np.arange(M), (q, M)).copy()
        cz = np.full((q, M), inf)                           # state "stayed on j"
        sz = np.full((q, M), -1, dtype=np.int64)
        for i in range(1, n):
            c = D[st + i]
            opt = np.full((4, q, M), inf)                   # options in the C++ order
            opt[0, :, 1:], opt[1, :, 1:] = ca[:, :-1], cz[:, :-1]
            opt[2, :, 2:], opt[3, :, 2:] = ca[:, :-2], cz[:, :-2]
            so = np.full((4, q, M), -1, dtype=np.int64)
            so[0, :, 1:], so[1, :, 1:] = sa[:, :-1], sz[:, :-1]
            so[2, :, 2:], so[3, :, 2:] = sa[:, :-2], sz[:, :-2]
            k = opt.argmin(0)
            best = np.take_along_axis(opt, k[None], 0)[0]
            frm = np.take_along_axis(so, k[None], 0)[0]
            ncz, nsz = ca + c, sa                           # stay (never two stays in a row)
            ca, sa = best + c, frm
            cz, sz = ncz, nsz
        zb = cz < ca
        cost[c0:c0 + q] = np.where(zb, cz, ca) / n
        begin[c0:c0 + q] = np.where(zb, sz, sa)
    return cost, begin


class LibraryDetector:
    """curated: list of (angles, frame_time, gt[, rec]); drop: labels to leave out of the
    library (to simulate exercises the library does not know)."""

    def __init__(self, curated, drop=()):
        """item[4] (optional): fk.rest_lengths of the take, who performed it (None: not known)."""
        self.takes = []
        for item in curated:
            th, ft, gt = item[:3]
            rec = item[3] if len(item) > 3 else th
            lengths = item[4] if len(item) > 4 else None
            x, step = ml.block_means(rec, ft, RATE_HZ)                        # [1]
            labs = sample_labels(gt, 1, step, len(x), len(th), drop)
            if len(x) < 2 or all(l is None for l in labs):
                continue                  # as LabelLibrary::build: nothing to learn from it
            self.takes.append({'x': x, 'labels': labs, 'gt': gt, 'th': th, 'ft': ft, 'lengths': lengths})
        self.std = Standardiser([t['x'][[l is not None for l in t['labels']]] for t in self.takes])
        self.vocab = sorted({l for t in self.takes for l in t['labels'] if l is not None})
        for t in self.takes:
            t['z'] = self.std(t['x'])
            t['lab'] = np.array([self.vocab.index(l) if l is not None else -1 for l in t['labels']])
        self._cut_offsets()                                                     # [7]

    # --- [3] label distances ------------------------------------------------------------
    def label_distances(self, z, lengths=None):
        """(dl, gap): dl[t, l] the best normalised DTW distance of the window centred on sample
        t to a library stretch whose middle sample is labelled l (inf when none),
        performer-aware: the distances to the takes of the take's own performer (lengths,
        fk.rest_lengths) and to the others' are found apart and combined by combine_groups()."""
        if FAST:
            return self.label_distances_fast(z, lengths)
        m = len(z)
        n = min(m, int(round(QUERY_SECONDS * RATE_HZ)) | 1)   # odd, so windows are centred
        starts = np.clip(np.arange(m) - n // 2, 0, m - n)
        own = self._own_takes(lengths)
        d2 = np.full((m, 2, len(self.vocab)), np.inf)
        for t, mine in zip(self.takes, own):
            g = 0 if mine else 1
            D = ml.sq_dists(z, t['z'])
            D[:, t['lab'] < 0] = np.inf       # unlabelled / dropped library samples never match
            cost, begin = subsequence_dtw(D, starts, n)
            ok = np.isfinite(cost)
            mid = np.where(ok, (np.maximum(begin, 0) + np.arange(len(t['z']))[None]) // 2, 0)
            labm = np.where(ok, t['lab'][mid], -1)
            for l in range(len(self.vocab)):
                d2[:, g, l] = np.minimum(d2[:, g, l], np.where(labm == l, cost, np.inf).min(1))
        return self.combine_groups(d2, any(own))

    def _own_takes(self, lengths):
        """Per library take: is it of the take's performer (same_performer)?"""
        return [self.same_performer(t['lengths'], lengths) for t in self.takes]

    @staticmethod
    def combine_groups(d2, any_own):
        """[3] d2[q, g, l]: distances of query q to label l in the takes of the take's own
        performer (g = 0) and of the others (g = 1). Other performers' takes lie further for
        every motion; they are scaled by gap = max(1, median over queries of the nearest
        other-performer label / median of the nearest own-performer label), over the queries
        where both are finite (the windows every HOP samples of the fast path, every sample's
        in the exact one; 1 when no library take is the performer's): dl = min(own, gap x
        other). Returns (dl, gap, own_nearest): own_nearest[q] says the query's nearest label
        is in the performer's own takes (the unknown threshold's reference, propose())."""
        gap = 1.0
        if any_own:
            o, x = d2[:, 0].min(1), d2[:, 1].min(1)
            both = np.isfinite(o) & np.isfinite(x)
            if both.any() and np.median(o[both]) > 0:
                gap = max(1.0, float(np.median(x[both]) / np.median(o[both])))
        o, x = d2[:, 0].min(1), (gap * d2[:, 1]).min(1)
        return np.minimum(d2[:, 0], gap * d2[:, 1]), gap, np.isfinite(o) & (o <= x)

    def _window_index(self, n):
        """Library windows every HOP samples: (take, start) and their mean feature vector."""
        key = (n, HOP)
        if getattr(self, '_widx_key', None) != key:
            where, desc = [], []
            for k, t in enumerate(self.takes):
                c = np.vstack([np.zeros((1, t['z'].shape[1])), t['z'].cumsum(0)])
                mk = len(t['z'])
                w = min(n, mk)
                for s in range(0, max(1, mk - n + 1), HOP):
                    if t['lab'][min(mk - 1, s + n // 2)] >= 0:
                        where.append((k, s))
                        desc.append((c[s + w] - c[s]) / w)
            self._widx, self._wdesc, self._widx_key = where, np.array(desc), key
        return self._widx, self._wdesc

    def label_distances_fast(self, z, lengths=None):
        """The fast path: windows every HOP samples (each sample takes the distances of the
        window centred nearest to it); for each window, subsequence DTW only against the
        library stretches [s - n/2, s + 3n/2) around the TOP_K library windows of each (label,
        group) whose mean feature vector is nearest to the query window's; group 0 = takes of
        the take's performer, 1 = the others (combine_groups)."""
        m = len(z)
        n = min(m, int(round(QUERY_SECONDS * RATE_HZ)) | 1)
        where, desc = self._window_index(n)
        own = self._own_takes(lengths)
        centres = np.arange(n // 2, max(n // 2 + 1, m - n // 2), HOP)
        starts = np.clip(centres - n // 2, 0, m - n)
        c = np.vstack([np.zeros((1, z.shape[1])), z.cumsum(0)])
        qdesc = (c[starts + n] - c[starts]) / n
        dd = ml.sq_dists(qdesc, desc)
        wl = np.array([self.takes[k]['lab'][min(len(self.takes[k]['z']) - 1, s + n // 2)] for k, s in where])
        wg = np.array([0 if own[k] else 1 for k, s in where])
        L = len(self.vocab)
        d2 = np.full((len(starts), 2, L), np.inf)
        for l in range(L):
            for g in (0, 1):
                idx = np.flatnonzero((wl == l) & (wg == g))
                if len(idx) == 0:
                    continue
                K = min(TOP_K, len(idx))
                top = idx[np.argpartition(dd[:, idx], K - 1, axis=1)[:, :K]]
                for q, s0 in enumerate(starts):
                    for w in top[q]:
                        self._align_stretch(z[s0:s0 + n], where[w], n, d2[q, g])
        dw, gap, own_nearest = self.combine_groups(d2, any(own))
        near = np.clip(np.round((np.arange(m) - centres[0]) / HOP).astype(int), 0, len(centres) - 1)
        return dw[near], gap, own_nearest[near]

    def _align_stretch(self, qz, window, n, row):
        """The fast path's alignment of query qz against the library stretch [s - n/2, s + 3n/2)
        around window (take, s): row[l] lowered to the least cost of a subsequence whose middle
        sample is labelled l."""
        k, s = window
        t = self.takes[k]
        a, b = max(0, s - n // 2), min(len(t['z']), s + n + n // 2)
        D = ml.sq_dists(qz, t['z'][a:b])
        D[:, t['lab'][a:b] < 0] = np.inf
        cost, begin = subsequence_dtw(D, [0], n)
        ok = np.isfinite(cost[0])
        if not ok.any():
            return
        mid = (np.maximum(begin[0], 0) + np.arange(b - a)) // 2
        labm = np.where(ok, t['lab'][a:b][mid], -1)
        for j in np.unique(labm[labm >= 0]):
            row[j] = min(row[j], cost[0][labm == j].min())

    def own_separation(self, lengths, n):
        """[6] How far apart the performer's own curated exercises lie (LabelEvidence::separation):
        for up to SEPARATION_WINDOWS of the own takes' windows wholly in one labelled clip, evenly
        spread, the fast path's distance to the nearest own window of another label (the same
        take's windows within 2n left out: their stretches overlap the query); the median, 0
        when there is none."""
        where, desc = self._window_index(n)
        own = self._own_takes(lengths)
        lab = lambda k, s: self.takes[k]['lab'][min(len(self.takes[k]['z']) - 1, s + n // 2)]
        whole = [i for i, (k, s) in enumerate(where) if own[k] and s + n <= len(self.takes[k]['z'])
                 and (self.takes[k]['lab'][s:s + n] == lab(k, s)).all()]
        if not whole:
            return 0.0
        count = min(len(whole), SEPARATION_WINDOWS)
        queries = [whole[i * len(whole) // count] for i in range(count)]
        dd = ml.sq_dists(desc[queries], desc)
        wl = np.array([lab(k, s) for k, s in where])
        near = []
        for qi, w in enumerate(queries):
            k, s = where[w]
            l = wl[w]
            qz = self.takes[k]['z'][s:s + n]
            row = np.full(len(self.vocab), np.inf)
            for j in range(len(self.vocab)):
                if j == l:
                    continue
                idx = np.array([i for i, (k2, s2) in enumerate(where)
                                if own[k2] and wl[i] == j and (k2 != k or abs(s2 - s) >= 2 * n)], dtype=int)
                if len(idx) == 0:
                    continue
                K = min(TOP_K, len(idx))
                for i in idx[np.argpartition(dd[qi, idx], K - 1)[:K]]:
                    self._align_stretch(qz, where[i], n, row)
            row[l] = np.inf          # a stretch may reach a clip of the query's own label
            near.append(row.min())
        near = np.array(near)
        near = near[np.isfinite(near)]
        return float(np.median(near)) if len(near) else 0.0

    # --- [4] change points ----------------------------------------------------------------
    @staticmethod
    def cut_candidates(th, ft, penalty_ratio=1.0):
        """The change points (frames) at penalty_ratio x the shipped penalty, as they are."""
        return ml.changepoint(th, ft, penalty=CP_PENALTY * penalty_ratio)   # long-take fix inside (mode='windows')

    def _cut_offsets(self):
        """[7] Each library take's cut convention, frames: (curated cut - nearest change point)
        for each of its cuts with a change point within +-1 s; offset_for() pools them per
        performer."""
        for t in self.takes:
            cand = self.cut_candidates(t['th'], t['ft'])
            t['offsets'] = []
            for c in t['gt']['cuts']:
                if cand:
                    d = c - min(cand, key=lambda f: abs(f - c))
                    if abs(d) <= 1.0 / t['ft']:
                        t['offsets'].append(d)

    @staticmethod
    def same_performer(a, b):
        """Every rest bone length within SAME_PERFORMER; False when either is unknown / empty."""
        return (a is not None and b is not None and len(a) > 0 and len(a) == len(b)
                and bool(np.all(np.abs(np.asarray(a) - b) <= SAME_PERFORMER * np.maximum(a, b))))

    @staticmethod
    def shrunk_offset(offsets):
        """median x max(0, 1 - se^2 / median^2), se = 1.2533 x s / sqrt(k) the standard error of
        the median (s the sample deviation, ddof 1); 0 below two offsets or at median 0."""
        k = len(offsets)
        if k < 2:
            return 0.0
        med = float(np.median(offsets))
        if med == 0.0:
            return 0.0
        se = 1.2533 * float(np.std(offsets, ddof=1)) / np.sqrt(k)
        return med * max(0.0, 1.0 - se * se / (med * med))

    def offset_for(self, lengths):
        """[7] The performer's convention: shrunk_offset() of the offsets of their curated takes
        (0 when the library has none of the performer; another performer's is not theirs).
        Returns (offset frames, whether the library has curated cuts of the performer)."""
        own = [d for t in self.takes if self.same_performer(t['lengths'], lengths) for d in t['offsets']]
        return self.shrunk_offset(own), bool(own)

    def _known(self, dl, votes, a, b, l):
        """A clip [a, b) keeps label l when a window of it votes for l and its summed distance to
        l is at most DISTINCT x its distance to every other label."""
        L = len(self.vocab)
        if l >= L or not np.any(votes[a:b] == l):
            return False
        mm = np.minimum(dl[a:b], 1e6).sum(0)
        return L == 1 or mm[l] <= DISTINCT * np.delete(mm, l).min()

    def _split(self, edges, dl, votes, split_bounds):
        """[5] Inside each clip, the split candidates at least a minimum clip from its ends cut it
        into pieces; each piece takes its cheapest label (summed costs, as [5b]) and equal neighbours
        join. The clip is split where that label changes when every part keeps its label by the
        rule of [6]: two exercises the library knows get a cut even where the change points at
        the full penalty missed it."""
        L = len(self.vocab)
        out = [edges[0]]
        for a, b in zip(edges[:-1], edges[1:]):
            inner = [w for w in split_bounds if a + MIN_CLIP_SAMPLES <= w <= b - MIN_CLIP_SAMPLES]
            if inner and L > 1:
                pe = [a] + inner + [b]
                lab = [int(np.minimum(dl[p:q], 1e6).sum(0).argmin()) for p, q in zip(pe[:-1], pe[1:])]
                keep = [k for k in range(1, len(lab)) if lab[k] != lab[k - 1]]
                e2 = [a] + [pe[k] for k in keep] + [b]
                l2 = [lab[0]] + [lab[k] for k in keep]
                if keep and all(self._known(dl, votes, p, q, l) for p, q, l in zip(e2[:-1], e2[1:], l2)):
                    out += e2[1:-1]
            out.append(b)
        return out

    def own_labels(self, lengths, n):
        """Per label: does a library window of the take's own performer (every HOP samples,
        labelled at its middle, as _window_index) carry it?"""
        own = self._own_takes(lengths)
        where, _ = self._window_index(n)
        flags = [False] * len(self.vocab)
        for k, s in where:
            if own[k]:
                t = self.takes[k]
                flags[int(t['lab'][min(len(t['z']) - 1, s + n // 2)])] = True
        return flags

    def _recognition_cuts(self, edges, dl, votes, threshold, own_label):
        """[5b] Inside each clip, the split into two parts of different nearest labels whose
        summed costs (each sample's distance, at most the threshold) are least, each part at least
        a minimum clip; the clip is cut there when both parts keep their labels by [6]'s rule on
        those costs and one of the two labels is the performer's own; the parts are split again.
        A change point next to such a cut whose two sides keep one label is dropped."""
        L = len(self.vocab)
        cost = np.minimum(np.minimum(dl, 1e6), threshold)
        P = np.vstack([np.zeros((1, L)), np.cumsum(cost, 0)])

        def sums(a, b):
            return P[b] - P[a]

        def keeps(a, b, l):
            mm = sums(a, b)
            return bool(np.any(votes[a:b] == l)) and mm[l] <= DISTINCT * np.delete(mm, l).min()

        def split(a, b, out):
            if b - a < 2 * MIN_CLIP_SAMPLES:
                return
            best = None
            for t in range(a + MIN_CLIP_SAMPLES, b - MIN_CLIP_SAMPLES + 1):
                l1, l2 = int(sums(a, t).argmin()), int(sums(t, b).argmin())
                if l1 == l2:
                    continue
                c = sums(a, t)[l1] + sums(t, b)[l2]
                if best is None or c < best[0]:
                    best = (c, t, l1, l2)
            if best is None:
                return
            _, t, l1, l2 = best
            if not (own_label[l1] or own_label[l2]) or not keeps(a, t, l1) or not keeps(t, b, l2):
                return
            split(a, t, out)
            out.append(t)
            split(t, b, out)

        rec, cut = [], [edges[0]]
        for a, b in zip(edges[:-1], edges[1:]):
            inside = []
            split(a, b, inside)
            rec += inside
            cut += inside + [b]
        if not rec:
            return edges
        kept = [cut[0]]
        for k in range(1, len(cut) - 1):
            e, before, after = cut[k], kept[-1], cut[k + 1]
            if e not in rec and (before in rec or after in rec):
                l = int(sums(before, e).argmin())
                if int(sums(e, after).argmin()) == l and keeps(before, e, l) and keeps(e, after, l):
                    continue
            kept.append(e)
        return kept + [cut[-1]]

    # --- proposals -------------------------------------------------------------------------
    def propose(self, th, ft, rec=None, lengths=None):
        """lengths: fk.rest_lengths of the take (None: the performer is not known). Returns
        {'cuts': [frame], 'clips': [{'first','last','label','confidence'}], 'dl', 'threshold',
        'step', 'offset' (frames), 'same_performer', 'gap'}."""
        x, step = ml.block_means(th if rec is None else rec, ft, RATE_HZ)      # [1]
        m = len(x)
        dl, gap, own_nearest = self.label_distances(self.std(x), lengths)       # [2] [3]
        best = dl.min(1)
        fin = np.isfinite(best)
        # [6] the unknown threshold: the median best distance of the samples whose nearest label
        # is the performer's own (every sample's when none is): a take mostly of exercises the
        # library does not know must not move it
        ref = fin & own_nearest if (fin & own_nearest).any() else fin
        threshold = ACCEPT_FACTOR * float(np.median(best[ref])) if ref.any() else 0.0
        # ... and at most how far apart the performer's own curated exercises lie: an exercise
        # the library does not know that is nearest one of the performer's own labels moves
        # even that median
        separation = (self.own_separation(lengths, min(m, int(round(QUERY_SECONDS * RATE_HZ)) | 1))
                      if any(self._own_takes(lengths)) else 0.0)
        if separation > 0:
            threshold = min(threshold, separation)
        votes = np.where(best <= threshold, dl.argmin(1), -1)
        # [4] segments between the change-point cuts (samples)
        cand = self.cut_candidates(th, ft)
        bounds = sorted({int(round((c - 1) / step)) for c in cand} - {0, m})
        edges = [0] + [b for b in bounds if 0 < b < m] + [m]
        if SPLIT_RATIO < 1:
            splits = sorted({int(round((c - 1) / step)) for c in self.cut_candidates(th, ft, SPLIT_RATIO)})
            edges = self._split(edges, np.minimum(dl, threshold), votes, splits)   # capped costs, as [5b] and [6]
        if any(self._own_takes(lengths)) and len(self.vocab) > 1:                   # [5b]
            own_label = self.own_labels(lengths, min(m, int(round(QUERY_SECONDS * RATE_HZ)) | 1))
            edges = self._recognition_cuts(edges, dl, votes, threshold, own_label)
        # [6] labels: Viterbi over segments; cost of label l = sum of d_l (at most the threshold)
        # over the segment's samples, of unknown (state L) = threshold x samples; with NEIGHBOURS 'differ'
        # neighbours may not share a known label (the change-point cut says the motion changed)
        L = len(self.vocab)
        segc = [np.append(np.minimum(np.minimum(dl[a:b], 1e6), threshold).sum(0), threshold * (b - a))
                for a, b in zip(edges[:-1], edges[1:])]
        F = segc[0].copy()
        back = []
        same = np.zeros((L + 1, L + 1))
        if NEIGHBOURS == 'differ':
            same[np.arange(L), np.arange(L)] = np.inf
        for k in range(1, len(segc)):
            prev = F[:, None] + same
            arg = prev.argmin(0)
            F = prev[arg, np.arange(L + 1)] + segc[k]
            back.append(arg)
        lab = [int(F.argmin())]
        for arg in reversed(back):
            lab.append(int(arg[lab[-1]]))
        lab = lab[::-1]
        if NEIGHBOURS == 'merge':
            keep = [k for k in range(1, len(lab)) if lab[k] != lab[k - 1] or lab[k] == L]
            edges = [0] + [edges[k] for k in keep] + [m]
            lab = [lab[0]] + [lab[k] for k in keep]
        # [7] cut frames with the performer's cut convention; [8] clips and confidences
        shift, same_performer = self.offset_for(lengths)
        if not USE_OFFSET:
            shift = 0.0
        cuts = [min(max(int(round(1 + e * step + shift)), 1), len(th) - 1) for e in edges[1:-1]]
        fe = [1] + cuts + [len(th)]
        clips = []
        for i, l in enumerate(lab):
            a, b = edges[i], edges[i + 1]
            known = self._known(np.minimum(dl, threshold), votes, a, b, l)   # no supporting window, or hardly nearer: unknown
            clips.append({'first': fe[i], 'last': fe[i + 1] - 1, 'label': self.vocab[l] if known else None,
                          'confidence': confidence(dl, votes, a, b, l) if known else 0.0})
        return {'cuts': cuts, 'clips': clips, 'dl': dl, 'threshold': threshold, 'separation': separation, 'step': step, 'offset': shift,
                'same_performer': same_performer, 'gap': gap}


def confidence(dl, votes, a, b, l):
    """LabelEvidence::confidence(): per sample voting for l, 1 - its distance to l / to the next
    label (1 without another, 0 when the next is at 0 too), 0 for the others, averaged over [a, b);
    to 3 decimals, halves away from 0 (std::round), at least 0.001."""
    d = np.minimum(dl[a:b], 1e6)
    if d.shape[1] > 1:
        nxt = np.delete(d, l, axis=1).min(1)
        m = np.where(nxt > 0, np.maximum(0.0, 1.0 - d[:, l] / np.where(nxt > 0, nxt, 1.0)), 0.0)
    else:
        m = np.ones(b - a)
    value = float(np.sum(np.where(votes[a:b] == l, m, 0.0))) / max(1, b - a)
    return max(0.001, math.floor(1000.0 * value + 0.5) / 1000.0)


def clip_frame_labels(clips, n):
    lab = [None] * n
    for c in clips:
        for f in range(c['first'], c['last'] + 1):
            lab[f] = c['label']
    return lab
