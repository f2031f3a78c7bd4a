# SPDX-License-Identifier: GPL-3.0-or-later
# Imports an FBX file with Blender's own FBX importer and prints what it made of it as one
# JSON line prefixed "MOCAPCUT-JSON ": the operator's result, the scene frame rate, every
# action (name, first and last keyed frame, number of F-curves), every armature's bones
# and, for the action assigned to the first armature, the world positions of its bone
# heads at the given action frames (counted from the action's first frame).
#
#   blender -b --factory-startup --python tests/tools/fbx_blender_import.py -- FILE.fbx [FRAME ...]
#
# Used by tests/core/tst_fbxblender.cpp when blender is on PATH.
import json
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
path = args[0]
frames = [int(a) for a in args[1:]]

bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.import_scene.fbx(filepath=path)
scene = bpy.context.scene
out = {
    "result": sorted(result),
    "fps": scene.render.fps / scene.render.fps_base,
    "actions": [{"name": a.name, "first": a.frame_range[0], "last": a.frame_range[1], "curves": len(a.fcurves)}
                for a in bpy.data.actions],
    "armatures": [],
}
for obj in bpy.data.objects:
    if obj.type != 'ARMATURE':
        continue
    arm = {"name": obj.name, "bones": [b.name for b in obj.data.bones], "heads": {}}
    action = obj.animation_data.action if obj.animation_data else None
    if action and not out["armatures"]:
        arm["action"] = action.name
        for f in frames:
            scene.frame_set(int(round(action.frame_range[0])) + f)
            arm["heads"][str(f)] = {b.name: list(obj.matrix_world @ b.head) for b in obj.pose.bones}
    out["armatures"].append(arm)
print("MOCAPCUT-JSON " + json.dumps(out))
