#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Where the bytes of a binary FBX 7.4 file go: every record's own bytes (header, name,
# properties, closing null record; children counted separately) summed by the path of
# record names, e.g. Objects/AnimationCurve/KeyTime. Prints the groups, largest first, with
# their share of the file and the key counts of the curves.
#
#   python3 tests/tools/fbx_size_breakdown.py FILE.fbx [--depth N]
import struct
import sys
from collections import defaultdict


def main():
    args = sys.argv[1:]
    depth = 3
    if "--depth" in args:
        i = args.index("--depth")
        depth = int(args[i + 1])
        del args[i:i + 2]
    data = open(args[0], "rb").read()
    sizes = defaultdict(int)
    counts = defaultdict(int)
    records(data, 27, len(data), [], depth, sizes, counts)
    total = len(data)
    accounted = sum(sizes.values())
    sizes["(magic, version, footer)"] = total - accounted
    print(f"{args[0]}: {total} bytes")
    for key, size in sorted(sizes.items(), key=lambda kv: -kv[1]):
        n = counts.get(key, 0)
        print(f"{size:10d} {100.0 * size / total:6.2f}%  {key}" + (f"  ({n} records)" if n else ""))


def records(data, pos, end, path, depth, sizes, counts):
    """Sums own bytes per path in [pos, end); returns the bytes it accounted for."""
    start = pos
    accounted = 0
    while pos + 13 <= end:
        rec_end, nprops, plen = struct.unpack_from("<III", data, pos)
        nlen = data[pos + 12]
        if rec_end == 0 and nlen == 0:
            key = "/".join(path[:depth] + ["(null)"]) if path else "(null)"
            sizes[key] += 13
            accounted += 13
            pos += 13
            if not path:
                break  # the top level's closing null record: the footer follows
            continue
        name = data[pos + 13:pos + 13 + nlen].decode("latin1")
        children = pos + 13 + nlen + plen
        key = "/".join((path + [name])[:depth])
        inner = records(data, children, rec_end, path + [name], depth, sizes, counts) if rec_end > children else 0
        sizes[key] += (rec_end - pos) - inner
        counts[key] += 1
        accounted += rec_end - pos
        pos = rec_end
    return accounted


if __name__ == "__main__":
    main()
