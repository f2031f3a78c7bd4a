#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Where the bytes of a binary FBX 7.4 file go: every record's own bytes (header, name,
# properties, closing null record; children counted separately) summed by the path of
# record names, e.g. Objects/AnimationCurve/KeyTime. Prints the groups, largest first, with
# their share of the file and the key counts of the curves. With --objects: the bytes of
# each kind of object (a Model, NodeAttribute, AnimationCurveNode or AnimationCurve with all
# its records), of its connections, and of the records outside Objects, per object and in
# all, with the key data (KeyTime, KeyValueFloat) apart from what a curve costs without it.
# With --keys: how many keys the curves keep of their clips' frames, what a key costs in the
# compressed arrays (its time and its value apart), and how far the rotation angles stray
# from a straight line over three frames (half their second difference, at the frames kept
# with both neighbours): when that is well above the writer's tolerance, no key can go.
#
#   python3 tests/tools/fbx_size_breakdown.py FILE.fbx [--depth N] [--objects | --keys]
import array
import struct
import sys
import zlib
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
    if "--keys" in args:
        args.remove("--keys")
        keys(open(args[0], "rb").read(), args[0])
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


def array_property(data, pos):
    """(decoded bytes, bytes in the file) of the array property at pos (type code, count, encoding, length)."""
    _count, encoding, length = struct.unpack_from("<III", data, pos + 1)
    stored = data[pos + 13:pos + 13 + length]
    return (zlib.decompress(stored) if encoding else stored), length


def object_id_and_name(data, start, kind):
    """The id (first property, 'L') and the name (second, 'S', before its \\x00\\x01Class) of an object record."""
    pos = start + 13 + len(kind)
    if data[pos] != ord("L"):
        return None, ""
    oid = struct.unpack_from("<q", data, pos + 1)[0]
    pos += 9
    if data[pos] != ord("S"):
        return oid, ""
    length = struct.unpack_from("<I", data, pos + 1)[0]
    return oid, data[pos + 5:pos + 5 + length].split(b"\x00")[0].decode("utf-8", "replace")


def keys(data, path):
    total = len(data)
    curves = []  # (id, times, values, bytes of the time array, bytes of the value array)
    node_names = {}  # curve node id -> "R", "T", "S"...
    parent = {}  # child id -> parent id, from the connections
    for name, start, end, children in top_records(data, 27, total):
        if name == "Connections":
            for _c, cstart, _cend, _cc in top_records(data, children, end):
                pos = cstart + 14
                kind_length = struct.unpack_from("<I", data, pos + 1)[0]
                pos += 5 + kind_length
                child, = struct.unpack_from("<q", data, pos + 1)
                owner, = struct.unpack_from("<q", data, pos + 10)
                parent.setdefault(child, owner)
        if name != "Objects":
            continue
        for kind, ostart, oend, ochildren in top_records(data, children, end):
            if kind == "AnimationCurveNode":
                oid, node_name = object_id_and_name(data, ostart, kind)
                node_names[oid] = node_name
            if kind != "AnimationCurve":
                continue
            arrays = {}
            for field, fstart, _fend, fchildren in top_records(data, ochildren, oend):
                if field in ("KeyTime", "KeyValueFloat"):
                    arrays[field] = array_property(data, fstart + 13 + len(field))
            curves.append((object_id_and_name(data, ostart, kind)[0], array.array("q", arrays["KeyTime"][0]),
                           array.array("f", arrays["KeyValueFloat"][0]), arrays["KeyTime"][1], arrays["KeyValueFloat"][1]))
    rotations = [(t, v) for cid, t, v, _tb, _vb in curves if node_names.get(parent.get(cid)) == "R"]
    curves = [(t, v, tb, vb) for _cid, t, v, tb, vb in curves]
    if not curves:
        print(f"{path}: no animation curves")
        return
    # Every curve keys its clip's first and last frame, so its span in frames is its clip's length.
    # Frames are step ticks apart, give or take the tick a custom frame rate rounds away.
    step = min((t[i + 1] - t[i] for t, _v, _tb, _vb in curves for i in range(len(t) - 1)), default=0)

    def frames(ticks):
        return round(ticks / step) if step else 0

    possible = sum(frames(t[-1] - t[0]) + 1 for t, _v, _tb, _vb in curves)
    kept = sum(len(t) for t, _v, _tb, _vb in curves)
    time_bytes = sum(tb for _t, _v, tb, _vb in curves)
    value_bytes = sum(vb for _t, _v, _tb, vb in curves)
    bends = sorted(abs(v[i - 1] + v[i + 1] - 2 * v[i]) / 2
                   for t, v in rotations for i in range(1, len(t) - 1)
                   if frames(t[i] - t[i - 1]) == 1 and frames(t[i + 1] - t[i]) == 1)
    print(f"{path}: {total} bytes, {len(curves)} curves")
    print(f"  keys kept: {kept} of {possible} frames ({100.0 * kept / possible:.1f} %)")
    print(f"  key arrays: {time_bytes + value_bytes} bytes ({100.0 * (time_bytes + value_bytes) / total:.1f} % of the file), "
          f"per key {time_bytes / kept:.2f} bytes of time and {value_bytes / kept:.2f} of value")
    if bends:
        def at(q):
            return bends[min(len(bends) - 1, int(q * len(bends)))]
        print(f"  rotation angles off the line through both neighbours (half the second difference, {len(bends)} "
              f"frames of {len(rotations)} curves): median {at(0.5):.4g}°, 10th percentile {at(0.1):.4g}°, 90th {at(0.9):.4g}°")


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
