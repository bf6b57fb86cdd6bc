<?xml version="1.0" encoding="UTF-8"?>
<!-- Grading scene: the same objects seen level and from the side
     (grazing reflections), exposure 0.6 (README: Grading a class). The sky box is
     ±10, so what the sky shows depends on where the eye is inside it. -->
<scene>
  <renderOrigin>world</renderOrigin>
  <cubemap>
    <name>Sky</name>
    <data><generator type="CubeGenSky"><size>64</size></generator></data>
  </cubemap>
  <mesh>
    <name>SkyBox</name>
    <data><generator type="MeshGenSkyBox"/></data>
  </mesh>
  <mesh>
    <name>Teapot</name>
    <data><generator type="MeshGenTeapot"><divisions>6</divisions></generator></data>
  </mesh>
  <material>
    <name>Mirror</name>
    <data>
      <type>ReflectionMap</type>
    </data>
  </material>
  <material>
    <name>SkyLight</name>
    <data>
      <type>Environment</type>
    </data>
  </material>
  <object>
    <name>Teapot</name>
    <data>
      <mesh>Teapot</mesh>
      <material>Mirror</material>
      <scale>0.45 0.6 0.5</scale>
      <rotation>10 30 0</rotation>
      <translation>-1.2 -0.4 0</translation>
    </data>
  </object>
  <object>
    <name>Ellipsoid</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Mirror</material>
      <scale>0.5 0.9 0.7</scale>
      <rotation>30 0 20</rotation>
      <translation>1.3 0.3 0.2</translation>
    </data>
  </object>
  <object>
    <name>MirrorFloor</name>
    <data>
      <mesh>Plane</mesh>
      <material>Mirror</material>
      <scale>2.6 2.5 1.2</scale>
      <translation>0 -1.1 0</translation>
    </data>
  </object>
  <object>
    <name>SkyBox</name>
    <data>
      <mesh>SkyBox</mesh>
      <material>SkyLight</material>
      <scale>0.1 0.1 0.1</scale>
      <translation>0 0 0</translation>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <rotation>0 -55 0</rotation>
      <translation>-5.5 0.2 3.5</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.014 0.0105</perspective>
      <exposure>0.6</exposure>
    </data>
  </object>
</scene>
