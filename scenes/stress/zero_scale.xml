<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): zero scale (1 1 0: a disc facing the camera, singular mWorld so mWorldIT = 0 and no normal; 0 0 0: a point), for every lit shader and the mirror -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <cubemap>
    <name>Sky</name>
    <data><generator type="CubeGenSky"><size>16</size></generator></data>
  </cubemap>
  <material>
    <name>A</name>
    <data>
      <type>CookTorrance</type>
      <roughness>1e-3</roughness>
    </data>
  </material>
  <material>
    <name>B</name>
    <data>
      <type>Phong</type>
    </data>
  </material>
  <material>
    <name>C</name>
    <data>
      <type>NormalMapped</type>
    </data>
  </material>
  <material>
    <name>D</name>
    <data>
      <type>ReflectionMap</type>
    </data>
  </material>
  <object>
    <name>CT</name>
    <data>
      <mesh>Ball</mesh>
      <material>A</material>
      <scale>0.5 0.5 0</scale>
      <translation>-1.5 0.6 0</translation>
    </data>
  </object>
  <object>
    <name>BP</name>
    <data>
      <mesh>Ball</mesh>
      <material>B</material>
      <scale>0.5 0.5 0</scale>
      <translation>-0.5 0.6 0</translation>
    </data>
  </object>
  <object>
    <name>NM</name>
    <data>
      <mesh>Ball</mesh>
      <material>C</material>
      <scale>0.5 0.5 0</scale>
      <translation>0.5 0.6 0</translation>
    </data>
  </object>
  <object>
    <name>RM</name>
    <data>
      <mesh>Ball</mesh>
      <material>D</material>
      <scale>0.5 0.5 0</scale>
      <translation>1.5 0.6 0</translation>
    </data>
  </object>
  <object>
    <name>Point</name>
    <data>
      <mesh>Ball</mesh>
      <material>B</material>
      <scale>0 0 0</scale>
      <translation>0 -0.8 0</translation>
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
