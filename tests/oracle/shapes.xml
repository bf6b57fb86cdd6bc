<?xml version="1.0" encoding="UTF-8"?>
<!-- Every shape and term the oracle draws (tests/test_oracle.py, scripts/oracle_bounds.py):
     a mirror ball in a sky box, a textured cube turned about two axes, a Cook-Torrance plane
     scaled unevenly, an ellipsoid (sphere scaled 1, 0.5, 0.8 and turned) in Blinn-Phong, a
     normal-mapped sphere (object space).  Default tessellations throughout. -->
<scene>
  <cubemap>
    <name>Sky</name>
    <data><generator type="CubeGenSky"/></data>
  </cubemap>
  <material>
    <name>Mirror</name>
    <data><type>ReflectionMap</type></data>
  </material>
  <material>
    <name>SkyLight</name>
    <data><type>Environment</type></data>
  </material>
  <material>
    <name>Checker</name>
    <data>
      <type>Phong</type>
      <diffuse><texture>Checker Board</texture></diffuse>
      <specular><color>60 60 60 255</color></specular>
      <shininess>20</shininess>
    </data>
  </material>
  <material>
    <name>Floor</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><color>90 160 90 255</color></diffuse>
      <roughness>0.3</roughness>
    </data>
  </material>
  <material>
    <name>Egg</name>
    <data>
      <type>Phong</type>
      <diffuse><color>230 180 60 255</color></diffuse>
      <shininess>30</shininess>
    </data>
  </material>
  <material>
    <name>Bumps</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><color>200 60 60 255</color></diffuse>
      <normal><texture>NormalMapped</texture></normal>
    </data>
  </material>
  <object>
    <name>SkyBox</name>
    <data><mesh>SkyBox</mesh><material>SkyLight</material></data>
  </object>
  <object>
    <name>Ground</name>
    <data>
      <mesh>Plane</mesh>
      <material>Floor</material>
      <scale>4 1 2.5</scale>
      <translation>0 -1.2 0</translation>
    </data>
  </object>
  <object>
    <name>Ball</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Mirror</material>
      <scale>0.9 0.9 0.9</scale>
      <translation>-1.6 0 0</translation>
    </data>
  </object>
  <object>
    <name>Box</name>
    <data>
      <mesh>Cube</mesh>
      <material>Checker</material>
      <scale>0.6 0.6 0.6</scale>
      <rotation>25 35 0</rotation>
      <translation>0.4 -0.3 0.5</translation>
    </data>
  </object>
  <object>
    <name>EggShape</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Egg</material>
      <scale>1 0.5 0.8</scale>
      <rotation>0 0 30</rotation>
      <translation>2.0 0.6 -0.5</translation>
    </data>
  </object>
  <object>
    <name>BumpBall</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Bumps</material>
      <scale>0.5 0.5 0.5</scale>
      <translation>0.3 1.1 -1</translation>
    </data>
  </object>
  <object>
    <name>Light1</name>
    <data type="SceneLight">
      <translation>2 4 4</translation>
      <intensity>14 14 14</intensity>
    </data>
  </object>
  <object>
    <name>Light2</name>
    <data type="SceneLight">
      <translation>-3 2 3</translation>
      <intensity>6 6 6</intensity>
    </data>
  </object>
  <object>
    <name>AmbientLight</name>
    <data type="SceneLight">
      <intensity>0.05 0.05 0.05</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <rotation>-12 0 0</rotation>
      <translation>0 1.5 7</translation>
      <zPlanes>0.1 1000</zPlanes>
      <perspective>0.1 0.1</perspective>
      <exposure>1</exposure>
    </data>
  </object>
</scene>
