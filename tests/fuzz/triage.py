#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Sorts a fuzz run's findings into MocapCut's own and Assimp's.

  triage.py FUZZ_BINARY ARTIFACT_DIR [--keep-assimp DIR]

Each crash-*, leak-*, timeout-*, oom-* and slow-unit-* file of ARTIFACT_DIR is run once through
FUZZ_BINARY (the libFuzzer target that found it) and the report's stack is read: a finding whose
innermost frame outside the sanitizer runtime, the C library and libstdc++ lies in libassimp
(or, for a leak, whose allocation stack passes through libassimp) is Assimp's own fault; any
other is ours and must be fixed. Prints one line per finding and exits 1 when one of them is
ours.

With --keep-assimp DIR, each of Assimp's findings for fuzz_assimp is written to DIR as the file
Assimp was given (the input without its format byte, with the format's extension), named by
its SHA-1, so tst_fuzzregression can feed it through the import helper process.
"""
import argparse
import hashlib
import os
import re
import subprocess
import sys

FRAME = re.compile(r'^\s*#\d+ 0x[0-9a-f]+ in (?P<func>.*?) (?P<where>\S+)$|^\s*#\d+ 0x[0-9a-f]+ +\((?P<module>[^)+]+)')
# Frames that only report or deliver the fault: the sanitizers and libFuzzer, libc (abort, raise,
# its string functions and ASan's interceptors of them), libstdc++ and the allocator.
RUNTIME = ('__sanitizer', 'libclang_rt', 'compiler-rt', 'sanitizer_common', 'asan_', 'ubsan_', 'lsan_', '__asan',
           '__interceptor_', 'libc.so', 'libc-', 'nptl/', 'signal/', 'stdlib/', 'string/', 'libstdc++', 'libgcc_s',
           'libFuzzer', 'fuzzer::', '__libc_', '__GI_', '/libc/', 'abort', 'raise', '__assert', 'operator new',
           'malloc', 'calloc', 'realloc', ' in str', ' in mem', ' in wcs')
EXTENSIONS = ['fbx', 'glb', 'gltf', 'dae']  # the fuzz_assimp format byte, modulo 4


def frames(report):
    """The frames of the report's first stack (the fault's, or the leak's allocation)."""
    out = []
    for line in report.splitlines():
        if FRAME.match(line):
            out.append(line.strip())
        elif out:
            break
    return out


def is_runtime(frame):
    return any(r in frame for r in RUNTIME)


def classify(report, kind):
    stack = frames(report)
    if not stack:
        return 'unknown', '(no stack in the report)'
    if kind == 'leak':
        where = next((f for f in stack if 'libassimp' in f or 'Assimp::' in f), None)
        if where:
            return 'assimp', where
        return 'ours', next((f for f in stack if not is_runtime(f)), stack[0])
    innermost = next((f for f in stack if not is_runtime(f)), stack[0])
    if 'libassimp' in innermost or 'Assimp::' in innermost or '/assimp/' in innermost:
        return 'assimp', innermost
    return 'ours', innermost


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('binary')
    ap.add_argument('artifacts')
    ap.add_argument('--keep-assimp', metavar='DIR')
    args = ap.parse_args()
    env = dict(os.environ)
    env.setdefault('ASAN_OPTIONS', 'symbolize=1:detect_leaks=1')
    ours = 0
    names = sorted(n for n in os.listdir(args.artifacts)
                   if n.split('-')[0] in ('crash', 'leak', 'timeout', 'oom', 'slow'))
    for name in names:
        path = os.path.join(args.artifacts, name)
        kind = name.split('-')[0]
        try:
            p = subprocess.run([args.binary, path, '-timeout=20', '-rss_limit_mb=2048'], capture_output=True,
                               text=True, errors='replace', timeout=120, env=env)
            report = p.stderr
        except subprocess.TimeoutExpired:
            report = ''
            kind = 'timeout'
        if kind in ('timeout', 'oom', 'slow'):
            # No stack for a hang: libFuzzer's timeout report prints the stack of the main thread.
            verdict, where = classify(report, 'crash') if frames(report) else ('unknown', '(hang without a stack)')
        else:
            verdict, where = classify(report, kind)
        print('%-7s %-8s %s  %s' % (verdict, kind, name, where[:160]))
        if verdict != 'assimp':
            ours += 1
        elif args.keep_assimp:
            with open(path, 'rb') as f:
                data = f.read()
            if len(data) >= 2:
                ext = EXTENSIONS[data[0] % 4]
                os.makedirs(args.keep_assimp, exist_ok=True)
                out = os.path.join(args.keep_assimp, '%s-%s.%s' % (kind, hashlib.sha1(data).hexdigest()[:12], ext))
                with open(out, 'wb') as f:
                    f.write(data[1:])
    print('%d finding(s), %d of them not Assimp\'s own' % (len(names), ours))
    return 1 if ours else 0


if __name__ == '__main__':
    sys.exit(main())
