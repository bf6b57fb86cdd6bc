<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): TexGenSphereNormalMap bumpRadius 0.5, resolution 1 -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <texture>
    <name>Bumps</name>
    <data><generator type="TexGenSphereNormalMap"><bumpRadius>0.5</bumpRadius><resolution>1</resolution></generator></data>
  </texture>
  <material>
    <name>A</name>
    <data>
      <type>NormalMapped</type>
      <normal><texture>Bumps</texture></normal>
    </data>
  </material>
  <material>
    <name>B</name>
    <data>
      <type>NormalMapped</type>
      <normal><texture>Bumps</texture></normal>
      <normalSpace>tangent</normalSpace>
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
