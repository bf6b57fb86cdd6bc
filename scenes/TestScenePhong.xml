<?xml version="1.0" encoding="UTF-8"?>
<!-- The course's Blinn-Phong scene: one textured Earth at the origin, ambient light 0.05.
     Where a file named in <file> is not found (scene folder, asset path, working
     directory), the <generator> beside it stands in for it (README: The scenes). -->
<scene>
  <texture>
    <name>EarthTexture</name>
    <data>
      <file>data/textures/Earth.png</file>
      <generator type="TexGenPlanetColor"/>
    </data>
  </texture>
  <material>
    <name>Ambient</name>
    <data>
      <type>Ambient</type>
      <diffuse><color>255 255 255 255</color></diffuse>
    </data>
  </material>
  <material>
    <name>EarthMaterial</name>
    <data>
      <type>Phong</type>
      <diffuse><texture>EarthTexture</texture></diffuse>
      <shininess>50</shininess>
    </data>
  </material>
  <object>
    <name>Earth</name>
    <data>
      <mesh>Sphere</mesh>
      <material>EarthMaterial</material>
      <scale>0.5 0.5 0.5</scale>
    </data>
  </object>
  <object>
    <name>LightObj0</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Ambient</material>
      <scale>0.1 0.1 0.1</scale>
      <translation>0.75 1.5 0</translation>
    </data>
  </object>
  <object>
    <name>Light0</name>
    <data type="SceneLight">
      <parent>LightObj0</parent>
      <intensity>1 1 1</intensity>
    </data>
  </object>
  <object>
    <name>LightObj1</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Ambient</material>
      <scale>0.1 0.1 0.1</scale>
      <translation>-0.75 -1.5 2</translation>
    </data>
  </object>
  <object>
    <name>Light1</name>
    <data type="SceneLight">
      <parent>LightObj1</parent>
      <intensity>1 1 1</intensity>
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
      <translation>0 0 10</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.01 0.01</perspective>
    </data>
  </object>
</scene>
