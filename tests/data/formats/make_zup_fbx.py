# blender -b --factory-startup --python make_zup_fbx.py -- IN.bvh OUT.fbx
# Imports a BVH with Blender's own importer and writes a binary FBX 7.4 whose up axis is Z
# (axis_up='Z', axis_forward='Y'; as 3ds Max and some studio pipelines write them) and whose
# unit is the centimetre (apply_unit_scale with a 0.01 scene unit scale): a reference file for
# the FBX reader's axis and unit normalisation, made by a peer, not by us.
import bpy, sys, builtins
_open = builtins.open
builtins.open = lambda file, mode='r', *a, **k: _open(file, mode.replace('U', ''), *a, **k)  # Debian 3.4 importer passes 'rU'
src, out = sys.argv[sys.argv.index('--') + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=src, rotate_mode='NATIVE', update_scene_fps=True, update_scene_duration=True)
scn = bpy.context.scene
print("IMPORTED", bpy.context.object.name, scn.frame_start, scn.frame_end, scn.render.fps)
bpy.ops.export_scene.fbx(filepath=out, use_selection=False, object_types={'ARMATURE'}, add_leaf_bones=False,
                         axis_up='Z', axis_forward='Y', apply_unit_scale=True, apply_scale_options='FBX_SCALE_UNITS',
                         bake_anim=True, bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False,
                         bake_anim_force_startend_keying=True, bake_anim_simplify_factor=0.0)
print("EXPORTED", out)
