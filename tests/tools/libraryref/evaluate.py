#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Leave-one-take-out evaluation of the `library` detector and of `changepoint`.

  /usr/bin/python3 evaluate.py loto [--fast]     # cut P/R/F1, edits, frame labels, per take + pooled
  /usr/bin/python3 evaluate.py unknown [--fast]  # drop one label from the library at a time
  /usr/bin/python3 evaluate.py missed [--fast]   # a change point removed: does the split step find the cut?
  /usr/bin/python3 evaluate.py penalties [--fast]  # leave-one-take-out at other change-point penalties
  /usr/bin/python3 evaluate.py long              # changepoint on concatenations 2.6 / 16 / 60 min
  /usr/bin/python3 evaluate.py long-library [--exact]  # library detector, held-out take repeated
                                                 # to 2.6 / 16 / 60 min (fast path by default)

--fast uses the fast path of the label distances (library.FAST), the one the C++ must use.

Only the annotated takes 13_29, 13_30, 14_14 are used; each held-out take's library is the
other two. Nothing is fitted on the held-out take.
"""
import json
import sys
import time

import numpy as np

import fk
import library as lib
import mocaplib as ml

TOLS = (0.5, 1.0)


FEATURES = 'directions'   # recognition features: 'angles' (8), 'directions' (24, pelvis frame), 'both'


def rec_features(take):
    th, _ = ml.features(take)
    if FEATURES == 'angles':
        return th
    import fk
    d = fk.directions(take)
    return d if FEATURES == 'directions' else np.hstack([th, d])


def curated(names):
    return [(*ml.features(t), ml.ground_truth(t), rec_features(t), fk.rest_lengths(t)) for t in names]


def label_scores(gt, clips, n, known):
    """(frames right among frames whose label the library knows, those frames,
        frames left unlabelled among frames of unknown labels, those frames)."""
    truth = ml.frame_labels(gt, n)
    prop = lib.clip_frame_labels(clips, n)
    kr = kn = ur = un = 0
    for f in range(1, n):
        t = truth[f]
        if t is None:
            continue
        if t in known:
            kn += 1
            kr += prop[f] == t
        else:
            un += 1
            ur += prop[f] is None
    return kr, kn, ur, un


def label_edits(gt, clips, n):
    """Relabels: true clips whose majority proposed label (over the clip's frames) is not the
    true label. By hand every true clip needs one label."""
    prop = lib.clip_frame_labels(clips, n)
    bad = 0
    for s in gt['segments']:
        vals = [prop[f] for f in range(s['start'], s['end'] + 1)]
        best = max(set(vals), key=vals.count)
        bad += best != s['label']
    return bad


def cut_row(gt, cuts):
    row = {}
    for tol in TOLS:
        m, nd, nt, offs = ml.score(gt, cuts, tol)
        row[tol] = (m, nd, nt)
    row['edits'] = ml.edits(gt, cuts)
    row['offsets'] = ml.score(gt, cuts, 0.5)[3]
    return row


def fmt_cut(rows):
    out = []
    for tol in TOLS:
        m = sum(r[tol][0] for r in rows)
        nd = sum(r[tol][1] for r in rows)
        nt = sum(r[tol][2] for r in rows)
        p, r, f = ml.prf(m, nd, nt)
        out.append(f'±{tol}: P {p:.3f} R {r:.3f} F1 {f:.3f} ({m}/{nd}/{nt})')
    e = {k: sum(r['edits'][k] for r in rows) for k in ('deletes', 'inserts', 'drags', 'total')}
    offs = [o for r in rows for o in r['offsets']]
    out.append(f"edits {e['total']} (del {e['deletes']} ins {e['inserts']} drag {e['drags']}) vs by hand "
               f"{sum(r[0.5][2] for r in rows)}; mean|off| {np.mean(offs) if offs else float('nan'):.3f}s")
    return '  '.join(out)


def loto(verbose=True):
    names = ml.ANNOTATED
    rows_lib, rows_cp, lab = [], [], []
    details = {}
    for held in names:
        t0 = time.time()
        det = lib.LibraryDetector(curated([t for t in names if t != held]))
        th, ft = ml.features(held)
        gt = ml.ground_truth(held)
        out = det.propose(th, ft, rec_features(held), fk.rest_lengths(held))
        rl = cut_row(gt, out['cuts'])
        rc = cut_row(gt, ml.changepoint(th, ft))
        rows_lib.append(rl)
        rows_cp.append(rc)
        known = set(det.vocab)
        ls = label_scores(gt, out['clips'], len(th), known)
        le = label_edits(gt, out['clips'], len(th))
        lab.append((*ls, le, len(gt['segments'])))
        details[held] = {'cuts': out['cuts'], 'true': gt['cuts'], 'threshold': out['threshold'],
                         'offset_frames': out['offset'], 'same_performer': out['same_performer'],
                         'gap': out['gap'],
                         'clips': [(c['first'], c['last'], c['label'], c['confidence']) for c in out['clips']]}
        if verbose:
            print(f'{held}: library  {fmt_cut([rl])}')
            print(f'{held}: changept {fmt_cut([rc])}')
            kr, kn, ur, un = ls
            print(f'{held}: labels known {kr}/{kn} = {kr / max(kn, 1):.3f}; unknown left unlabelled {ur}/{un}; '
                  f'relabels {le}/{len(gt["segments"])}; thr {out["threshold"]:.2f} (own exercises {out["separation"]:.2f} apart) offset {out["offset"] + 0.0:+.1f} fr '
                  f'(own performer in the library: {out["same_performer"]}; gap {out["gap"]:.3f}); '
                  f'{time.time() - t0:.1f}s')
            print(f'   cuts {out["cuts"]}  true {gt["cuts"]}')
            own = [d for t in det.takes if det.same_performer(t['lengths'], fk.rest_lengths(held)) for d in t['offsets']]
            print('   cut offsets (curated - nearest change point) of the library takes: '
                  + '; '.join(f"{n} {t['offsets']}" for n, t in zip([x for x in names if x != held], det.takes))
                  + f'; pooled for the performer {len(own)} -> {out["offset"] + 0.0:.3f}')
            print('   clips ' + ' | '.join(f"{c['first']}-{c['last']} {c['label']} {c['confidence']:.2f}" for c in out['clips']))
    kr, kn, ur, un = (sum(x[i] for x in lab) for i in range(4))
    le, ns = sum(x[4] for x in lab), sum(x[5] for x in lab)
    print(f'POOLED library   {fmt_cut(rows_lib)}')
    print(f'POOLED changept  {fmt_cut(rows_cp)}')
    ed = sum(r['edits']['total'] for r in rows_lib)
    nt = sum(r[0.5][2] for r in rows_lib)
    print(f'POOLED labels: known-frame accuracy {kr / kn:.3f} ({kr}/{kn}); unknown frames unlabelled '
          f'{(ur / un) if un else float("nan"):.3f} ({ur}/{un}); cut+label edits {ed + le} vs by hand {nt + ns}')
    return details


def unknown(verbose=True):
    """Every (held-out take, label of it the library knows): drop the label from the library."""
    names = ml.ANNOTATED
    tot = np.zeros(4)
    rows = []
    for held in names:
        th, ft = ml.features(held)
        gt = ml.ground_truth(held)
        libnames = [t for t in names if t != held]
        libl = {s['label'] for t in libnames for s in ml.ground_truth(t)['segments']}
        for L in sorted({s['label'] for s in gt['segments']} & libl):
            det = lib.LibraryDetector(curated(libnames), drop=(L,))
            out = det.propose(th, ft, rec_features(held), fk.rest_lengths(held))
            kr, kn, ur, un = label_scores(gt, out['clips'], len(th), set(det.vocab))
            # the naturally unknown labels of the held-out take count too, but report the dropped one
            truth = ml.frame_labels(gt, len(th))
            prop = lib.clip_frame_labels(out['clips'], len(th))
            dn = sum(1 for f in range(len(th)) if truth[f] == L)
            du = sum(1 for f in range(len(th)) if truth[f] == L and prop[f] is None)
            rc = cut_row(gt, out['cuts'])
            rows.append(rc)
            tot += (kr, kn, du, dn)
            if verbose:
              print(f'{held} without {L:16s}: dropped frames unlabelled {du}/{dn} = {du / dn:.3f}; '
                  f'known accuracy {kr / kn:.3f}; cuts ±0.5 {rc[0.5][0]}/{rc[0.5][1]}/{rc[0.5][2]}; thr {out["threshold"]:.2f} (own exercises {out["separation"]:.2f} apart); '
                  f'proposed {" ".join(map(str, out["cuts"]))}',
                  flush=True)
    kr, kn, du, dn = tot
    print(f'POOLED drop-one-label: unknown frames left unlabelled {du / dn:.3f} ({int(du)}/{int(dn)}); '
          f'known-frame accuracy {kr / kn:.3f}; cuts {fmt_cut(rows)}')


def long_takes(minutes=(2.7, 16, 60), modes=('capped', 'windows')):
    """changepoint on concatenations of the three annotated takes (T-pose rows dropped, cuts where
    the label changes): with the old 2,048-sample cap and with the overlapping-window fix (what
    the product and the library detector use)."""
    names = list(ml.ANNOTATED)
    for mode in modes:
        for mins in minutes:
            parts = ml.concatenation_parts(names, mins)
            th, ft, gt = ml.concatenate(parts)
            t0 = time.time()
            cuts = ml.changepoint(th, ft, mode=mode)
            r = cut_row(gt, cuts)
            print(f'changepoint {mode:15s} {len(th) * ft / 60:5.1f} min ({len(parts)} takes, {len(gt["cuts"])} cuts): '
                  f'{fmt_cut([r])}  [{time.time() - t0:.0f}s]', flush=True)


def long_library(minutes=(2.7, 16, 60)):
    """The library detector on long takes: the held-out take repeated (library = the other two)."""
    names = ml.ANNOTATED
    for mins in minutes:
        rows, lab = [], np.zeros(4)
        t0 = time.time()
        for held in names:
            det = lib.LibraryDetector(curated([t for t in names if t != held]))
            parts = ml.concatenation_parts([held], mins)
            th, ft, gt, rec = ml.concatenate(parts, rec_features)
            out = det.propose(th, ft, rec, fk.rest_lengths(held))
            rows.append(cut_row(gt, out['cuts']))
            lab += label_scores(gt, out['clips'], len(th), set(det.vocab))
        kr, kn, ur, un = lab
        print(f'library {len(th) * ft / 60:5.1f} min (each held-out take repeated): {fmt_cut(rows)}; '
              f'known-frame accuracy {kr / kn:.3f}, unknown unlabelled {ur / max(un, 1):.3f}  [{time.time() - t0:.0f}s]', flush=True)


def missed():
    """Each held-out take's change point nearest a true cut (within 1 s) removed in turn: is the
    cut still proposed within 0.5 s, with the split step [5] and without?"""
    names = ml.ANNOTATED
    found, n = {True: [], False: []}, 0
    shipped = lib.SPLIT_RATIO
    for held in names:
        det = lib.LibraryDetector(curated([t for t in names if t != held]))
        th, ft = ml.features(held)
        gt = ml.ground_truth(held)
        full = lib.LibraryDetector.cut_candidates(th, ft)
        for c in gt['cuts']:
            near = min(full, key=lambda f: abs(f - c))
            if abs(near - c) > 1.0 / ft:
                continue
            n += 1
            for split in (True, False):
                lib.SPLIT_RATIO = shipped if split else 1.0
                det.cut_candidates = lambda th_, ft_, r=1.0, near=near: [
                    x for x in lib.LibraryDetector.cut_candidates(th_, ft_, r) if not (r == 1.0 and x == near)]
                out = det.propose(th, ft, rec_features(held), fk.rest_lengths(held))
                found[split] += [f'{held}:{x}' for x in out['cuts'] if abs(x - c) <= 0.5 / ft]
    lib.SPLIT_RATIO = shipped
    print(f'removed {n} change points; recovered with the split step {len(found[True])}: {" ".join(found[True])}; '
          f'without {len(found[False])}')


def penalties(values=(0.2, 0.35, 0.5, 0.7, 1.0)):
    """Leave-one-take-out with the change-point penalty moved off its shipped value (a take
    where the change points over- or under-segment), with and without the split step [5]."""
    import contextlib, io
    shipped = lib.CP_PENALTY, lib.SPLIT_RATIO
    for p in values:
        for ratio in (1.0, shipped[1]):
            lib.CP_PENALTY, lib.SPLIT_RATIO = p, ratio
            buf = io.StringIO()
            with contextlib.redirect_stdout(buf):
                loto(verbose=False)
            pooled = [l for l in buf.getvalue().splitlines() if l.startswith('POOLED')]
            print(f'penalty {p:4} split {"on " if ratio < 1 else "off"}: {pooled[0][17:]} | {pooled[2][15:]}', flush=True)
    lib.CP_PENALTY, lib.SPLIT_RATIO = shipped


if __name__ == '__main__':
    what = sys.argv[1] if len(sys.argv) > 1 else 'loto'
    if '--fast' in sys.argv:
        lib.FAST = True
    if what == 'loto':
        loto()
    elif what == 'unknown':
        unknown()
    elif what == 'missed':
        missed()
    elif what == 'penalties':
        penalties()
    elif what == 'long':
        long_takes()
    elif what == 'long-library':
        lib.FAST = '--exact' not in sys.argv   # the exact path is slow in numpy at 60 min
        long_library()
    else:
        sys.exit(__doc__)
