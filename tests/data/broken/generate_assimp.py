#!/usr/bin/env python3
"""Writes the broken FBX/glTF files of this folder from the reference files in
../formats (see README.md, section "FBX and glTF"). Run from this folder."""
import json, os, struct

FORMATS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'formats')


def src(name):
    with open(os.path.join(FORMATS, name), 'rb') as f:
        return f.read()


def write(name, data):
    with open(name, 'wb') as f:
        f.write(data)


fbx = src('cmu_13_29_first6s_blender.fbx')
glb = src('cmu_13_29_first6s_blender.glb')
write('fbx_truncated_half.fbx', fbx[:len(fbx) // 2])
write('fbx_truncated_header.fbx', fbx[:100])
write('fbx_empty.fbx', b'')
write('fbx_garbage.fbx', b'Kaydara FBX Binary  \x00\x1a\x00' + bytes(range(256)) * 8)
write('glb_truncated_half.glb', glb[:len(glb) // 2])
write('glb_truncated_header.glb', glb[:20])
# A GLB whose JSON chunk is cut short: the header's lengths still claim the whole file.
json_len = struct.unpack_from('<I', glb, 12)[0]
write('glb_bad_json.glb', glb[:20] + glb[20:20 + json_len // 3] + b' ' * (json_len - json_len // 3) + glb[20 + json_len:])
write('gltf_not_json.gltf', b'{"asset": {"version": "2.0"}, "nodes": [')
