<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): normal-map texels decoding to a non-unit vector (constant 128,128,128 → (1,1,1)/255) and to ≈ zero (a 127/128 texture, linearly filtered between texels) -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <texture>
    <name>Half</name>
    <data><file>half_grey.png</file></data>
  </texture>
  <material>
    <name>A</name>
    <data>
      <type>NormalMapped</type>
      <normal><color>128 128 128 255</color></normal>
    </data>
  </material>
  <material>
    <name>B</name>
    <data>
      <type>NormalMapped</type>
      <normal><texture>Half</texture></normal>
    </data>
  </material>
  <object>
    <name>Left</name>
    <data>
      <mesh>Ball</mesh>
      <material>A</material>
      <translation>-1.1 0 0</translation>
    </data>
  </object>
  <object>
    <name>Right</name>
    <data>
      <mesh>Ball</mesh>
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
