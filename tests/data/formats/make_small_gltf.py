#!/usr/bin/env python3
"""Writes the small hand-made glTF files of this folder (see ../PROVENANCE.md):
no_animation.gltf (a three-node chain, no animation), partial_keys.gltf (the same
chain, 30 fps, keys on Hips and Head only: Spine keeps its rest pose) and
partial_keys_external.gltf + .bin (the same with its buffer in a separate file)."""
import base64, json, math, struct

NODES = [
    {"name": "Hips", "translation": [0, 1, 0], "children": [1]},
    {"name": "Spine", "translation": [0, 0.2, 0], "children": [2]},
    {"name": "Head", "translation": [0, 0.3, 0], "children": [3]},
    {"name": "Head_end", "translation": [0, 0.1, 0]},
]


def gltf(animations, buffer, uri=None):
    doc = {"asset": {"version": "2.0", "generator": "MocapCut tests/data/formats/make_small_gltf.py"},
           "scene": 0, "scenes": [{"nodes": [0]}], "nodes": NODES}
    if animations:
        doc["animations"] = animations
        doc["buffers"] = [{"byteLength": len(buffer),
                           "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}]
        doc["bufferViews"] = [{"buffer": 0, "byteOffset": 0, "byteLength": 12},
                              {"buffer": 0, "byteOffset": 12, "byteLength": 48},
                              {"buffer": 0, "byteOffset": 60, "byteLength": 36}]
        doc["accessors"] = [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [2 / 30]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}]
    return json.dumps(doc, indent=1) + "\n"


times = [0, 1 / 30, 2 / 30]
quats = []
for i in range(3):  # 0, 10, 20 degrees about Z
    a = math.radians(10 * i) / 2
    quats += [0, 0, math.sin(a), math.cos(a)]
moves = [0, 1, 0, 0.1, 1, 0, 0.2, 1, 0]
buf = struct.pack('<3f', *times) + struct.pack('<12f', *quats) + struct.pack('<9f', *moves)
anim = [{"name": "wave", "samplers": [{"input": 0, "output": 1}, {"input": 0, "output": 2}],
         "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                      {"sampler": 1, "target": {"node": 0, "path": "translation"}},
                      {"sampler": 0, "target": {"node": 2, "path": "rotation"}}]}]
open('no_animation.gltf', 'w').write(gltf(None, b''))
open('partial_keys.gltf', 'w').write(gltf(anim, buf))
open('partial_keys_external.gltf', 'w').write(gltf(anim, buf, 'partial_keys_external.bin'))
open('partial_keys_external.bin', 'wb').write(buf)
