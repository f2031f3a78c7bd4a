#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Loop finder on the annotated segments of the CMU takes (docs/EVALUATION.md, "Loops").

For every segment of every ground-truth file, runs
    mocapcut-cli loop TAKE.bvh --range START:END --json
and prints a Markdown table: the segment's autocorrelation peak (periodicity), whether a
loop was proposed, its frames and cycles, its seam jump (pose distance last -> first
frame) in units of the segment's own median frame-to-frame pose change, and the naive
loop's (the segment as annotated) in the same unit. A segment counts as cyclic when its
label is one of --cyclic (default: the labels every one of whose segments has a clear
autocorrelation peak, see --min-periodicity); the summary line gives the share of cyclic
segments whose seam is within --target x the median, and the non-cyclic ones refused.

With --cycle-costs, also a second table: for every cyclic segment, how much rougher the best
loop of each cycle count K is than the smoothest loop, in the segment's median frame-to-frame
steps of the same windowed seam metric (the unit of the finder's "Automatic" rule, which takes
the longest loop within one step), and the K it chose.

Usage: scripts/evaluate-loops.py [--cli build/app/mocapcut-cli] [--bvh DIR] [--cycle-costs] GT.json...
(default: tests/data/groundtruth/*.json with the takes of tests/data/cmu/bvh).
"""
import argparse
import glob
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_loop(cli, bvh, start, end, extra):
    out = subprocess.run([cli, 'loop', bvh, '--range', f'{start}:{end}', '--json'] + extra,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--cli', default=os.path.join(ROOT, 'build', 'app', 'mocapcut-cli'))
    p.add_argument('--bvh', default=os.path.join(ROOT, 'tests', 'data', 'cmu', 'bvh'))
    p.add_argument('--target', type=float, default=1.5, help='seam jump goal, in median frame-to-frame changes')
    p.add_argument('--cyclic', default='', help='comma-separated labels that count as cyclic (default: decided by the data)')
    p.add_argument('--min-periodicity', type=float, default=0.5,
                   help='a label is cyclic when all its segments have an autocorrelation peak of at least this')
    p.add_argument('--cycles', type=int, default=0, help='pass --cycles K to the CLI')
    p.add_argument('--blend', type=int, default=12, help='frames of the seam blend measured beside the raw seam (0: none)')
    p.add_argument('--exhaustive', action='store_true',
                   help='also the smallest raw seam any loop of >= 0.3 s in the segment has (slow)')
    p.add_argument('--cycle-costs', action='store_true',
                   help='also the extra seam cost of each cycle count, in median frame steps')
    p.add_argument('truth', nargs='*')
    a = p.parse_args()
    files = a.truth or sorted(glob.glob(os.path.join(ROOT, 'tests', 'data', 'groundtruth', '*.json')))
    extra = ['--cycles', str(a.cycles)] if a.cycles > 0 else []
    if a.blend > 0:
        extra += ['--blend', str(a.blend)]
    if a.exhaustive:
        extra += ['--exhaustive']
    rows = []
    for f in files:
        gt = json.load(open(f))
        bvh = os.path.join(a.bvh, os.path.basename(gt['bvh_file']) if 'bvh_file' in gt else gt['take'] + '.bvh')
        segs = gt['segments']
        for s in segs:
            r = run_loop(a.cli, bvh, s['start'], s['end'], extra)
            rows.append((gt['take'], s, r))
        # Two actions in one clip: from the middle of a segment to the middle of the next.
        for s, t in zip(segs, segs[1:]):
            m = {'start': (s['start'] + s['end']) // 2, 'end': (t['start'] + t['end']) // 2,
                 'label': f"{s['label']}+{t['label']}", 'mixed': True}
            rows.append((gt['take'], m, run_loop(a.cli, bvh, m['start'], m['end'], extra)))
    if a.cyclic:
        cyclic = set(a.cyclic.split(','))
    else:
        by_label = {}
        for _, s, r in rows:
            if s.get('mixed'):
                continue
            by_label.setdefault(s['label'], []).append(r['periodicity'])
        cyclic = {l for l, v in by_label.items() if min(v) >= a.min_periodicity}
    print('| take | frames | label | cyclic | periodicity | loop | cycles | seam / median | blended seam / median '
          '(largest blend step) | naive seam / median |' + (' smallest possible raw seam / median |' if a.exhaustive else ''))
    print('|---|---|---|---|---|---|---|---|---|---|' + ('---|' if a.exhaustive else ''))
    ok = n_cyc = refused = n_non = naive_ok = blend_ok = blend_seam_ok = 0
    for take, s, r in rows:
        is_cyc = s['label'] in cyclic
        if r['found']:
            loop = f"{r['loop']['first']}-{r['loop']['last']}"
            cycles = str(r['loop']['cycles'])
            seam = f"{r['seamRatio']:.2f}"
            b = r.get('blend')
            blended = f"{b['seamRatio']:.2f} ({b['largestStepRatio']:.2f})" if b else ''
        else:
            loop, cycles, seam, blended, b = 'refused', '', '', '', None
        if is_cyc:
            n_cyc += 1
            ok += 1 if r['found'] and r['seamRatio'] <= a.target else 0
            naive_ok += 1 if r['naiveSeamRatio'] <= a.target else 0
            blend_ok += 1 if b and max(b['seamRatio'], b['largestStepRatio']) <= a.target else 0
            blend_seam_ok += 1 if b and b['seamRatio'] <= a.target else 0
        else:
            n_non += 1
            refused += 0 if r['found'] else 1
        print(f"| {take} | {s['start']}-{s['end']} | {s['label']} | {'yes' if is_cyc else 'no'} | {r['periodicity']:.2f} | "
              f"{loop} | {cycles} | {seam} | {blended} | {r['naiveSeamRatio']:.1f} |" + (f" {r['smallestSeamRatio']:.2f} |" if a.exhaustive else ''))
    print()
    print(f'cyclic labels: {", ".join(sorted(cyclic))}')
    print(f'cyclic segments with seam <= {a.target}x median: {ok}/{n_cyc}'
          f' ({100.0 * ok / max(1, n_cyc):.0f} %); naive loops: {naive_ok}/{n_cyc}')
    if a.blend > 0:
        print(f'with the {a.blend}-frame seam blend, seam <= {a.target}x median: {blend_seam_ok}/{n_cyc}'
              f' ({100.0 * blend_seam_ok / max(1, n_cyc):.0f} %); seam and every blended step: {blend_ok}/{n_cyc}'
              f' ({100.0 * blend_ok / max(1, n_cyc):.0f} %)')
    print(f'non-cyclic segments refused: {refused}/{n_non}')
    if a.cycle_costs:
        print_cycle_costs([(t, s, r) for t, s, r in rows if s['label'] in cyclic and r['found']])
    return 0


def print_cycle_costs(rows):
    """Seam metric of the best loop per cycle count minus the smallest, in median metric steps."""
    print()
    print('| take | frames | label | chosen K | extra seam cost of K cycles (median frame steps): K=1, 2, 3, ... |')
    print('|---|---|---|---|---|')
    for take, s, r in rows:
        best = {}
        for c in r['candidates']:
            best[c['cycles']] = min(best.get(c['cycles'], float('inf')), c['seamMetric'])
        smallest = min(best.values())
        step = r['medianMetricStep'] or 1.0
        costs = ', '.join(f'{(best[k] - smallest) / step:.2f}' for k in sorted(best))
        print(f"| {take} | {s['start']}-{s['end']} | {s['label']} | {r['loop']['cycles']} | {costs} |")


if __name__ == '__main__':
    sys.exit(main())
