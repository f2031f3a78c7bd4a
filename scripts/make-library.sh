#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes a test library of N distinct takes for the library benchmarks (docs/PERFORMANCE.md):
# DIR/take-0001.bvh ... with MIN_FRAMES-MAX_FRAMES frames each (default 5,000-10,000; the
# 10,000-take library of short takes uses 600-1,200), cut from the CMU takes in tests/data
# (take i: source i mod 5, a different start row and a different length, so no two files
# have the same bytes and no cache dedupes them; rows wrap round the source as
# make-long-take.sh does, keeping frame 0, the T-pose, first), DIR/library.mocapcut listing
# them (SHA-256 and frame count recorded, no cuts), and DIR/truth/take-XXXX.json ground
# truth for the takes of every CURATED_EVERY-th round of the five sources cut from an annotated one (for
# `mocapcut-cli project import-truth --gt-dir DIR/truth`). Keep DIR outside the repository.
#
#   scripts/make-library.sh N DIR [CURATED_EVERY [MIN_FRAMES MAX_FRAMES]]      (default 10, 5000 10000)
set -e
cd "$(dirname "$0")/.."
N="$1"
DIR="$2"
EVERY="${3:-10}"
MIN_FRAMES="${4:-5000}"
MAX_FRAMES="${5:-10000}"
case "$N" in ''|*[!0-9]*) echo "make-library.sh: N must be a positive integer, not '$N'" >&2; exit 1 ;; esac
case "$EVERY" in ''|*[!0-9]*) echo "make-library.sh: CURATED_EVERY must be a positive integer, not '$EVERY'" >&2; exit 1 ;; esac
case "$MIN_FRAMES$MAX_FRAMES" in ''|*[!0-9]*) echo "make-library.sh: MIN_FRAMES and MAX_FRAMES must be positive integers" >&2; exit 1 ;; esac
[ -n "$DIR" ] || { echo "usage: make-library.sh N DIR [CURATED_EVERY [MIN_FRAMES MAX_FRAMES]]" >&2; exit 1; }
[ "$N" -ge 1 ] && [ "$N" -le 10000 ] || { echo "make-library.sh: N must be 1 to 10000" >&2; exit 1; }
[ "$MIN_FRAMES" -ge 100 ] && [ "$MAX_FRAMES" -ge "$MIN_FRAMES" ] || { echo "make-library.sh: need 100 <= MIN_FRAMES <= MAX_FRAMES" >&2; exit 1; }
mkdir -p "$DIR/truth"
python3 - "$N" "$DIR" "$EVERY" "$PWD/tests/data" "$MIN_FRAMES" "$MAX_FRAMES" <<'PY'
import hashlib, json, os, sys

n_takes, out_dir, every, data = int(sys.argv[1]), sys.argv[2], int(sys.argv[3]), sys.argv[4]
min_frames, max_frames = int(sys.argv[5]), int(sys.argv[6])
names = ["13_29", "13_30", "13_31", "14_14", "14_20"]
sources = []
for name in names:
    with open(os.path.join(data, "cmu", "bvh", name + ".bvh"), "rb") as f:
        lines = f.read().replace(b"\r\n", b"\n").split(b"\n")
    m = lines.index(b"MOTION")
    frame_time = next(l for l in lines[m:m + 4] if l.startswith(b"Frame Time:"))
    rows = [l for l in lines[m + 3:] if l.strip()]
    gt_path = os.path.join(data, "groundtruth", name + ".json")
    labels = None
    if os.path.exists(gt_path):
        with open(gt_path) as f:
            gt = json.load(f)
        labels = [None] * len(rows)
        for s in gt["segments"]:
            for fr in range(s["start"], min(s["end"], len(rows) - 1) + 1):
                labels[fr] = s["label"]
    sources.append((name, b"\n".join(lines[:m]) + b"\n", frame_time, rows, labels))

takes = []
for i in range(n_takes):
    name, head, frame_time, rows, labels = sources[i % len(sources)]
    cycle = len(rows) - 1
    # 7919 is prime: with the default range (5,001 lengths) every take below 5001 gets its own
    # length; start rows differ from round to round, so no two files are the same.
    length = min_frames + (i * 7919) % (max_frames - min_frames + 1)
    start = (i // len(sources)) * 97 % cycle
    picked = [1 + (start + k) % cycle for k in range(length - 1)]
    body = b"\n".join(rows[r] for r in picked)
    text = head + b"MOTION\nFrames: %d\n" % length + frame_time + b"\n" + rows[0] + b"\n" + body + b"\n"
    take = "take-%04d" % (i + 1)
    with open(os.path.join(out_dir, take + ".bvh"), "wb") as f:
        f.write(text)
    takes.append({"name": take,
                  "source": {"relative": take + ".bvh", "absolute": os.path.abspath(os.path.join(out_dir, take + ".bvh")),
                             "sha256": hashlib.sha256(text).hexdigest(), "frameCount": length},
                  "detection": {"method": "swing", "param": 0.5, "cutoffHz": 0.5, "minGapSeconds": 0},
                  "cuts": [], "clips": [{"label": "", "excluded": False}]})
    if labels is not None and (i // len(sources)) % every == 0:
        frame_labels = [None] + [labels[r] for r in picked]
        segments, cuts = [], []
        for fr in range(1, length):
            lab = frame_labels[fr]
            if lab is None:
                continue
            if segments and segments[-1]["label"] == lab and segments[-1]["end"] == fr - 1:
                segments[-1]["end"] = fr
            else:
                if segments:
                    cuts.append(fr)
                segments.append({"start": fr, "end": fr, "label": lab})
        with open(os.path.join(out_dir, "truth", take + ".json"), "w") as f:
            json.dump({"take": take, "fps": 120, "frames": length, "cuts": cuts, "segments": segments}, f)

with open(os.path.join(out_dir, "library.mocapcut"), "w") as f:
    json.dump({"format": "mocapcut-project", "formatVersion": 2, "generator": "make-library.sh", "labels": [], "takes": takes}, f, indent=1)
print("%s: %d takes, %d with ground truth" % (os.path.join(out_dir, "library.mocapcut"), n_takes,
                                               len(os.listdir(os.path.join(out_dir, "truth")))))
PY
