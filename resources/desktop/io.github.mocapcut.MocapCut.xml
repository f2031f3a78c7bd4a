<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-mocapcut-project">
    <comment>MocapCut segmentation project</comment>
    <comment xml:lang="zh_CN">MocapCut 分割项目</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="io.github.mocapcut.MocapCut"/>
    <glob pattern="*.mocapcut"/>
    <magic priority="60">
      <match type="string" offset="0:256" value="&quot;mocapcut-project&quot;"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>Biovision hierarchical motion capture data</comment>
    <comment xml:lang="zh_CN">Biovision 层级运动捕捉数据</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.bvh"/>
    <magic priority="50">
      <match type="string" offset="0:3" value="HIERARCHY"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-amc">
    <comment>Acclaim motion capture data (AMC)</comment>
    <comment xml:lang="zh_CN">Acclaim 运动捕捉数据 (AMC)</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.amc"/>
  </mime-type>
  <mime-type type="application/x-fbx">
    <comment>Autodesk FBX 3D scene</comment>
    <comment xml:lang="zh_CN">Autodesk FBX 三维场景</comment>
    <glob pattern="*.fbx"/>
    <magic priority="50">
      <match type="string" offset="0" value="Kaydara FBX Binary"/>
    </magic>
  </mime-type>
  <mime-type type="model/vnd.collada+xml">
    <comment>Collada 3D scene</comment>
    <comment xml:lang="zh_CN">Collada 三维场景</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.dae"/>
  </mime-type>
  <mime-type type="application/x-asf">
    <comment>Acclaim skeleton file (ASF)</comment>
    <comment xml:lang="zh_CN">Acclaim 骨架文件 (ASF)</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.asf"/>
  </mime-type>
</mime-info>
