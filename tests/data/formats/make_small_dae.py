#!/usr/bin/env python3
"""Writes z_up_cm.dae (see ../PROVENANCE.md): a Collada 1.4.1 chain Hips > Spine > Head
in centimetres with Z up, 30 fps, three frames: Hips moves 10 cm along X per frame and
turns 10 degrees per frame about the up axis. Checks units and up axis of the reader."""
import math


def matrix(tx, ty, tz, degrees_about_z=0.0):
    c, s = math.cos(math.radians(degrees_about_z)), math.sin(math.radians(degrees_about_z))
    m = [c, -s, 0, tx, s, c, 0, ty, 0, 0, 1, tz, 0, 0, 0, 1]  # row-major, as Collada writes it
    return ' '.join('%.9g' % v for v in m)


frames = 3
times = ' '.join('%.9g' % (f / 30) for f in range(frames))
keys = ' '.join(matrix(10 * f, 0, 100, 10 * f) for f in range(frames))
print_ = open('z_up_cm.dae', 'w').write
print_(f'''<?xml version="1.0" encoding="utf-8"?>
<!-- Written for MocapCut by tests/data/formats/make_small_dae.py -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="centimeter" meter="0.01"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_animations>
    <animation id="Hips_move">
      <source id="Hips_time">
        <float_array id="Hips_time_array" count="{frames}">{times}</float_array>
        <technique_common><accessor source="#Hips_time_array" count="{frames}" stride="1"><param name="TIME" type="float"/></accessor></technique_common>
      </source>
      <source id="Hips_matrix">
        <float_array id="Hips_matrix_array" count="{16 * frames}">{keys}</float_array>
        <technique_common><accessor source="#Hips_matrix_array" count="{frames}" stride="16"><param name="TRANSFORM" type="float4x4"/></accessor></technique_common>
      </source>
      <sampler id="Hips_sampler">
        <input semantic="INPUT" source="#Hips_time"/>
        <input semantic="OUTPUT" source="#Hips_matrix"/>
      </sampler>
      <channel source="#Hips_sampler" target="Hips/transform"/>
    </animation>
  </library_animations>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="Hips" name="Hips" sid="Hips" type="JOINT">
        <matrix sid="transform">{matrix(0, 0, 100)}</matrix>
        <node id="Spine" name="Spine" sid="Spine" type="JOINT">
          <matrix sid="transform">{matrix(10, 0, 20)}</matrix>
          <node id="Head" name="Head" sid="Head" type="JOINT">
            <matrix sid="transform">{matrix(0, 0, 30)}</matrix>
          </node>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
''')
