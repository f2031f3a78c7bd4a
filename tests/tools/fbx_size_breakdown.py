#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Where the bytes of a binary FBX 7.4 file go: every record's own bytes (header, name,
# properties, closing null record; children counted separately) summed by the path of
# record names, e.g. Objects/AnimationCurve/KeyTime. Prints the groups, largest first, with
# their share of the file and the key counts of the curves. With --objects: the bytes of
# each kind of object (a Model, NodeAttribute, AnimationCurveNode or AnimationCurve with all
# its records), of its connections, and of the records outside Objects, per object and in
# all, with the key data (KeyTime, KeyValueFloat) apart from what a curve costs without it.
#
#   python3 tests/tools/fbx_size_breakdown.py FILE.fbx [--depth N] [--objects]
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
    if "--objects" in args:
        args.remove("--objects")
        data = open(args[0], "rb").read()
        objects(data)
        return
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


def top_records(data, pos, end):
    """(name, start, end, children start) of the records in [pos, end)."""
    out = []
    while pos + 13 <= end:
        rec_end, nprops, plen = struct.unpack_from("<III", data, pos)
        nlen = data[pos + 12]
        if rec_end == 0 and nlen == 0:
            break
        out.append((data[pos + 13:pos + 13 + nlen].decode("latin1"), pos, rec_end, pos + 13 + nlen + plen))
        pos = rec_end
    return out


def objects(data):
    total = len(data)
    bytes_of = defaultdict(int)
    count = defaultdict(int)
    ids = {}
    key_bytes = 0
    for name, start, end, children in top_records(data, 27, total):
        if name == "Objects":
            for kind, ostart, oend, ochildren in top_records(data, children, end):
                bytes_of[kind] += oend - ostart
                count[kind] += 1
                if data[ostart + 13 + len(kind)] == ord("L"):
                    ids[struct.unpack_from("<q", data, ostart + 14 + len(kind))[0]] = kind
                if kind == "AnimationCurve":
                    for field, fstart, fend, _ in top_records(data, ochildren, oend):
                        if field in ("KeyTime", "KeyValueFloat"):
                            key_bytes += fend - fstart - 13 - len(field) - 13  # the array's bytes, not its record
            bytes_of["Objects (record, closing null records)"] += (end - start) - sum(
                oe - os for _, os, oe, _ in top_records(data, children, end))
        elif name == "Connections":
            for _, cstart, cend, _ in top_records(data, children, end):
                child = struct.unpack_from("<q", data, cstart + 13 + 1 + 1 + 4 + 2 + 1)[0]
                bytes_of["connections of " + ids.get(child, "?")] += cend - cstart
                count["connections of " + ids.get(child, "?")] += 1
            bytes_of["Connections (record, closing null record)"] += (end - start) - sum(
                ce - cs for _, cs, ce, _ in top_records(data, children, end))
        else:
            bytes_of[name] += end - start
            count[name] += 1
    bytes_of["AnimationCurve"] -= key_bytes
    bytes_of["key times and values (compressed arrays)"] = key_bytes
    bytes_of["(magic, version, closing null record, footer)"] = total - sum(bytes_of.values())
    print(f"{sys.argv[1]}: {total} bytes")
    print(f"{'bytes':>10} {'share':>7} {'count':>6} {'each':>7}  what")
    for key, size in sorted(bytes_of.items(), key=lambda kv: -kv[1]):
        n = count.get(key, 0)
        each = f"{size / n:7.0f}" if n else " " * 7
        print(f"{size:10d} {100.0 * size / total:6.2f}% {n if n else '':>6} {each}  {key}" + (" (without its key arrays)" if key == "AnimationCurve" else ""))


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
