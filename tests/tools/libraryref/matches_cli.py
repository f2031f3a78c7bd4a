#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The C++ library detector gives the reference's proposals, value by value.

  /usr/bin/python3 matches_cli.py    # exit 0 when they agree, 1 with the differences listed

Leave one take out over the annotated takes (evaluate.py loto --fast) against
`mocapcut-cli evaluate --method library --cross-validate --json` on the same takes: the cuts, and
per clip its frames, its label and its confidence (within 0.002: the CLI prints three decimals and
computes the label distances in float32). The features are computed afresh (a private cache), so
a change to the C++ features shows here too. Registered with CTest as libraryref_matches_cli.

Environment: MOCAPCUT_CLI, MOCAPCUT_DATA as for mocaplib.py.
"""
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
from contextlib import redirect_stdout

try:
    import numpy  # noqa: F401  (the reference is numpy)
except ImportError:
    print('skipped: no numpy for this python (apt-get install python3-numpy)')
    sys.exit(77)   # CTest's SKIP_RETURN_CODE

CACHE = tempfile.mkdtemp(prefix='mocapcut-libraryref-')
os.environ['MOCAPCUT_CACHE'] = CACHE   # before mocaplib reads it

import evaluate  # noqa: E402
import library as lib  # noqa: E402
import mocaplib as ml  # noqa: E402

CONFIDENCE_TOLERANCE = 0.002


def cli_folds():
    """Per take: (cuts, clips as (first, last, label, confidence)) from the CLI's cross-validation."""
    gt = tempfile.mkdtemp(prefix='mocapcut-libraryref-gt-')
    try:
        for take in ml.ANNOTATED:
            shutil.copy(os.path.join(ml.GT_DIR, take + '.json'), gt)
        out = subprocess.run([ml.CLI, 'evaluate', '--method', 'library', '--cross-validate', '--gt-dir', gt,
                              '--take-dir', ml.TAKE_DIR, '--json'], check=True, capture_output=True, text=True).stdout
    finally:
        shutil.rmtree(gt)
    folds = {}
    for take in json.loads(out)['takes']:
        name = os.path.splitext(os.path.basename(take.get('take') or take.get('file') or ''))[0]
        folds[name] = (list(take['cuts']),
                       [(c['first'], c['last'], c['label'], c['confidence']) for c in take['clips']])
    return folds


def main():
    lib.FAST = True
    try:
        with redirect_stdout(io.StringIO()):
            reference = evaluate.loto(verbose=False)
        cli = cli_folds()
    finally:
        shutil.rmtree(CACHE, ignore_errors=True)
    problems = []
    compared = 0
    for take in ml.ANNOTATED:
        if take not in cli:
            problems.append(f'{take}: not in the CLI output (takes: {sorted(cli)})')
            continue
        ref, (cuts, clips) = reference[take], cli[take]
        if list(ref['cuts']) != cuts:
            problems.append(f'{take}: cuts {cuts}, reference {list(ref["cuts"])}')
        if len(ref['clips']) != len(clips):
            problems.append(f'{take}: {len(clips)} clips, reference {len(ref["clips"])}')
            continue
        for (rf, rl, rlab, rconf), (f, l, lab, conf) in zip(ref['clips'], clips):
            compared += 1
            if (rf, rl, rlab) != (f, l, lab):
                problems.append(f'{take}: clip {f}-{l} {lab}, reference {rf}-{rl} {rlab}')
            elif abs(rconf - conf) > CONFIDENCE_TOLERANCE:
                problems.append(f'{take}: clip {f}-{l} {lab} confidence {conf:.3f}, reference {rconf:.3f}')
    for p in problems:
        print(p)
    print(f'{len(ml.ANNOTATED)} folds, {compared} clips compared: '
          + ('the CLI matches the reference' if not problems else f'{len(problems)} differences'))
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
