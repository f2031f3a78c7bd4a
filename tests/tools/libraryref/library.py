#!/usr/bin/env python3
"""The `library` detector, reference implementation (numpy).

From curated takes (confirmed cuts + labelled clips) it proposes, for a new take, cut candidates
and a label with a confidence for each proposed clip (None = unknown). docs/EVALUATION.md
describes the algorithm; the steps are marked [1]..[8] below.

    det = LibraryDetector([(angles, frame_time, gt, rec), ...])      # the curated takes
    out = det.propose(angles, frame_time, rec)                         # a new take
    out['cuts'], out['clips'] = [frame], [{'first', 'last', 'label', 'confidence'}]

angles: frames x 8 bone angles (radians, what `mocapcut-cli features` prints), used by the
change-point part; rec: frames x D recognition features (fk.directions: the 8 limb bones as unit
vectors in the pelvis frame, D = 24; the angles work too, worse). gt: {'cuts', 'segments' with
'start', 'end', 'label'} in BVH frames (frame 0 = T-pose, never labelled).
"""
import numpy as np

import mocaplib as ml

# Settings: docs/EVALUATION.md lists each with how it was chosen.
RATE_HZ = 10.0          # analysis rate (as the change-point detector and the similarity search)
QUERY_SECONDS = 2.5     # query window = the change-point embedding window (one slow cycle)
VELOCITY_WEIGHT = 0.7   # as SequencePreparer (similarity search); not tuned here
ACCEPT_FACTOR = 2.0     # unknown when a clip matches > 2 x the take's typical best distance
REFINE = True           # re-locate each cut with the window/2 = 1.25 s embedding within +-0.5 s
USE_OFFSET = True       # shift cuts by the library's median (curated - proposed) offset
NEIGHBOURS = 'differ'   # 'merge': neighbours with the same known label become one clip (the cut
                        # is dropped); 'differ': neighbours may not share a known label
CP_PENALTY = 0.35       # the change-point detector's penalty (its shipped default)
SCALE_FLOOR, VEL_FLOOR = 0.05, 0.01   # as SequencePreparer::statistics
# Fast path (what the C++ must do for a 10-min take against a 1-h library in 2 s): query windows
# every HOP samples, DTW only against the stretches around the TOP_K library windows nearest by
# window mean. FAST = False is the exact computation (every window, every library sample).
FAST = False
HOP = 5                 # 0.5 s = the protocol tolerance
TOP_K = 2               # per label
DISTINCT = 0.95        # a clip keeps its label when its distance to it <= 0.95 x to any other
SPLIT_RATIO = 0.5       # [5] split candidates: the change points at this share of the penalty
SAME_PERFORMER = 0.01   # [7] same performer: every rest bone length within 1 %
MIN_PERFORMER_OFFSETS = 3   # [7] the performer's own convention from this many curated offsets
PER_PERFORMER = True    # [7] False: the whole library's convention for every take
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
        self.takes = []
        for item in curated:
            th, ft, gt = item[:3]
            rec = item[3] if len(item) > 3 else th
            lengths = item[4] if len(item) > 4 else None
            x, step = ml.block_means(rec, ft, RATE_HZ)                        # [1]
            labs = sample_labels(gt, 1, step, len(x), len(th), drop)
            self.takes.append({'x': x, 'labels': labs, 'gt': gt, 'th': th, 'ft': ft, 'lengths': lengths})
        self.std = Standardiser([t['x'][[l is not None for l in t['labels']]] for t in self.takes])
        self.vocab = sorted({l for t in self.takes for l in t['labels'] if l is not None})
        for t in self.takes:
            t['z'] = self.std(t['x'])
            t['lab'] = np.array([self.vocab.index(l) if l is not None else -1 for l in t['labels']])
        self.offset_frames = self._cut_offset()                                 # [7]

    # --- [3] label distances ------------------------------------------------------------
    def label_distances(self, z):
        """dl[t, l]: best normalised DTW distance of the window centred on sample t to a library
        stretch whose middle sample is labelled l (inf when none)."""
        if FAST:
            return self.label_distances_fast(z)
        m = len(z)
        n = min(m, int(round(QUERY_SECONDS * RATE_HZ)) | 1)   # odd, so windows are centred
        starts = np.clip(np.arange(m) - n // 2, 0, m - n)
        dl = np.full((m, len(self.vocab)), np.inf)
        for t in self.takes:
            D = ml.sq_dists(z, t['z'])
            D[:, t['lab'] < 0] = np.inf       # unlabelled / dropped library samples never match
            cost, begin = subsequence_dtw(D, starts, n)
            ok = np.isfinite(cost)
            mid = np.where(ok, (np.maximum(begin, 0) + np.arange(len(t['z']))[None]) // 2, 0)
            labm = np.where(ok, t['lab'][mid], -1)
            for l in range(len(self.vocab)):
                dl[:, l] = np.minimum(dl[:, l], np.where(labm == l, cost, np.inf).min(1))
        return dl

    def _window_index(self, n):
        """Library windows every HOP samples: (take, start) and their mean feature vector."""
        key = (n, HOP)
        if getattr(self, '_widx_key', None) != key:
            where, desc = [], []
            for k, t in enumerate(self.takes):
                c = np.vstack([np.zeros((1, t['z'].shape[1])), t['z'].cumsum(0)])
                for s in range(0, max(1, len(t['z']) - n + 1), HOP):
                    if t['lab'][min(len(t['z']) - 1, s + n // 2)] >= 0:
                        where.append((k, s))
                        desc.append((c[s + n] - c[s]) / n)
            self._widx, self._wdesc, self._widx_key = where, np.array(desc), key
        return self._widx, self._wdesc

    def label_distances_fast(self, z):
        """The fast path: windows every HOP samples (each sample takes the distances of the
        window centred nearest to it); for each window, subsequence DTW only against the
        library stretches [s - n/2, s + 3n/2) around the TOP_K library windows of each label
        whose mean feature vector is nearest to the query window's."""
        m = len(z)
        n = min(m, int(round(QUERY_SECONDS * RATE_HZ)) | 1)
        where, desc = self._window_index(n)
        centres = np.arange(n // 2, max(n // 2 + 1, m - n // 2), HOP)
        starts = np.clip(centres - n // 2, 0, m - n)
        c = np.vstack([np.zeros((1, z.shape[1])), z.cumsum(0)])
        qdesc = (c[starts + n] - c[starts]) / n
        dd = ml.sq_dists(qdesc, desc)
        wl = np.array([self.takes[k]['lab'][min(len(self.takes[k]['z']) - 1, s + n // 2)] for k, s in where])
        top = []
        for l in range(len(self.vocab)):
            idx = np.flatnonzero(wl == l)
            if len(idx) == 0:
                continue
            K = min(TOP_K, len(idx))
            top.append(idx[np.argpartition(dd[:, idx], K - 1, axis=1)[:, :K]])
        top = np.hstack(top)
        dw = np.full((len(starts), len(self.vocab)), np.inf)
        for q, s0 in enumerate(starts):
            qz = z[s0:s0 + n]
            for w in top[q]:
                k, s = where[w]
                t = self.takes[k]
                a, b = max(0, s - n // 2), min(len(t['z']), s + n + n // 2)
                D = ml.sq_dists(qz, t['z'][a:b])
                D[:, t['lab'][a:b] < 0] = np.inf
                cost, begin = subsequence_dtw(D, [0], n)
                ok = np.isfinite(cost[0])
                if not ok.any():
                    continue
                mid = (np.maximum(begin[0], 0) + np.arange(b - a)) // 2
                labm = np.where(ok, t['lab'][a:b][mid], -1)
                for l in np.unique(labm[labm >= 0]):
                    dw[q, l] = min(dw[q, l], cost[0][labm == l].min())
        near = np.clip(np.round((np.arange(m) - centres[0]) / HOP).astype(int), 0, len(centres) - 1)
        return dw[near]

    # --- [4] change points ----------------------------------------------------------------
    @staticmethod
    def cut_candidates(th, ft, penalty_ratio=1.0):
        cuts = ml.changepoint(th, ft, penalty=CP_PENALTY * penalty_ratio)   # long-take fix inside (mode='windows')
        return ml.refine_cuts(th, ft, cuts) if REFINE else cuts

    def _cut_offset(self):
        """[7] Cut offset convention, frames: median of (curated cut - nearest candidate) over
        the library takes' own cuts, candidates within +-1 s; each take's list is kept for the
        per-performer convention (offset_for)."""
        offs = []
        for t in self.takes:
            cand = self.cut_candidates(t['th'], t['ft'])
            t['offsets'] = []
            for c in t['gt']['cuts']:
                if cand:
                    d = c - min(cand, key=lambda f: abs(f - c))
                    if abs(d) <= 1.0 / t['ft']:
                        t['offsets'].append(d)
            offs += t['offsets']
        return float(np.median(offs)) if offs else 0.0

    @staticmethod
    def same_performer(a, b):
        return (a is not None and b is not None and len(a) == len(b)
                and bool(np.all(np.abs(np.asarray(a) - b) <= SAME_PERFORMER * np.maximum(a, b))))

    def offset_for(self, lengths):
        """[7] The performer's convention (their curated takes' offsets, when at least
        MIN_PERFORMER_OFFSETS) or the whole library's."""
        own = [d for t in self.takes if self.same_performer(t['lengths'], lengths) for d in t['offsets']]
        if PER_PERFORMER and len(own) >= MIN_PERFORMER_OFFSETS:
            return float(np.median(own))
        return self.offset_frames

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
        into pieces; each piece takes its nearest label (summed distance) and equal neighbours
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

    # --- proposals -------------------------------------------------------------------------
    def propose(self, th, ft, rec=None, lengths=None):
        """Returns {'cuts': [frame], 'clips': [{'first','last','label','confidence'}], 'dl',
        'threshold', 'step'}."""
        x, step = ml.block_means(th if rec is None else rec, ft, RATE_HZ)      # [1]
        m = len(x)
        dl = self.label_distances(self.std(x))                                  # [2] [3]
        best = dl.min(1)
        fin = np.isfinite(best)
        threshold = ACCEPT_FACTOR * float(np.median(best[fin])) if fin.any() else 0.0
        votes = np.where(best <= threshold, dl.argmin(1), -1)
        # [4] segments between the change-point cuts (samples)
        cand = self.cut_candidates(th, ft)
        bounds = sorted({int(round((c - 1) / step)) for c in cand} - {0, m})
        edges = [0] + [b for b in bounds if 0 < b < m] + [m]
        if SPLIT_RATIO < 1:
            splits = sorted({int(round((c - 1) / step)) for c in self.cut_candidates(th, ft, SPLIT_RATIO)})
            edges = self._split(edges, dl, votes, splits)
        # [6] labels: Viterbi over segments; cost of label l = sum of d_l over the segment's
        # samples, of unknown (state L) = threshold x samples; with NEIGHBOURS 'differ'
        # neighbours may not share a known label (the change-point cut says the motion changed)
        L = len(self.vocab)
        segc = [np.append(np.minimum(dl[a:b], 1e6).sum(0), threshold * (b - a))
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
        # [7] cut frames with the library's offset convention; [8] clips and confidences
        shift = self.offset_for(lengths) if USE_OFFSET else 0.0
        cuts = [min(max(int(round(1 + e * step + shift)), 1), len(th) - 1) for e in edges[1:-1]]
        fe = [1] + cuts + [len(th)]
        clips = []
        for i, l in enumerate(lab):
            a, b = edges[i], edges[i + 1]
            known = self._known(dl, votes, a, b, l)   # no supporting window, or hardly nearer: unknown
            clips.append({'first': fe[i], 'last': fe[i + 1] - 1, 'label': self.vocab[l] if known else None,
                          'confidence': round(float(np.mean(votes[a:b] == l)), 3) if known else 0.0})
        return {'cuts': cuts, 'clips': clips, 'dl': dl, 'threshold': threshold, 'step': step, 'offset': shift}


def clip_frame_labels(clips, n):
    lab = [None] * n
    for c in clips:
        for f in range(c['first'], c['last'] + 1):
            lab[f] = c['label']
    return lab
