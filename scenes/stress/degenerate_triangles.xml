<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): an OBJ with zero-area triangles (repeated and collinear vertices) and no normals, next to a sphere squashed to zero thickness -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <mesh>
    <name>Degenerate</name>
    <data><file>degenerate.obj</file></data>
  </mesh>
  <material>
    <name>A</name>
    <data>
      <type>Phong</type>
    </data>
  </material>
  <material>
    <name>B</name>
    <data>
      <type>CookTorrance</type>
      <roughness>1e-3</roughness>
    </data>
  </material>
  <object>
    <name>Obj</name>
    <data>
      <mesh>Degenerate</mesh>
      <material>A</material>
      <translation>-1.1 0 0</translation>
    </data>
  </object>
  <object>
    <name>ObjCT</name>
    <data>
      <mesh>Degenerate</mesh>
      <material>B</material>
      <translation>1.1 0 0</translation>
    </data>
  </object>
  <object>
    <name>Key</name>
    <data type="SceneLight">
      <translation>0 1.5 6</translation>
      <intensity>5 5 5</intensity>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <translation>0 0 6</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.01 0.01</perspective>
      <exposure>2</exposure>
    </data>
  </object>
  <object>
    <name>Ambient</name>
    <data type="SceneLight">
      <intensity>0.05 0.05 0.05</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>
</scene>
