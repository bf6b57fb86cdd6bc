<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): the camera inside a sphere and a cube (back faces culled: the far walls are seen from inside only through the sky box and the objects around) -->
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
    <name>Sky</name>
    <data>
      <type>Environment</type>
    </data>
  </material>
  <material>
    <name>D</name>
    <data>
      <type>ReflectionMap</type>
    </data>
  </material>
  <object>
    <name>SkyBox</name>
    <data>
      <mesh>SkyBox</mesh>
      <material>Sky</material>
    </data>
  </object>
  <object>
    <name>Shell</name>
    <data>
      <mesh>Ball</mesh>
      <material>A</material>
      <scale>2 2 2</scale>
      <translation>0 0 6</translation>
    </data>
  </object>
  <object>
    <name>Box</name>
    <data>
      <mesh>Cube</mesh>
      <material>B</material>
      <translation>0 0 6.2</translation>
    </data>
  </object>
  <object>
    <name>Mirror</name>
    <data>
      <mesh>Ball</mesh>
      <material>D</material>
      <translation>0 0 2</translation>
    </data>
  </object>
  <object>
    <name>Key</name>
    <data type="SceneLight">
      <translation>0 0 6</translation>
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
