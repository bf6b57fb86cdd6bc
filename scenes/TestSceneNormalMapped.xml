<?xml version="1.0" encoding="UTF-8"?>
<!-- The course's normal-mapping scene: left red with the built-in generated disc normal map
     (NormalMapped), right the Earth with its normal map (object space).
     Where a file named in <file> is not found (scene folder, asset path, working
     directory), the <generator> beside it stands in for it (README: The scenes). -->
<scene>
  <background>0.6 0.8 0.9</background>
  <texture>
    <name>EarthTexture</name>
    <data>
      <file>data/textures/heightmaps/earthmap1k.jpg</file>
      <generator type="TexGenPlanetColor"/>
    </data>
  </texture>
  <texture>
    <name>SphereNormalMapTexture</name>
    <data>
      <file>data/textures/normalmaps/earthNormalMap_1k.png</file>
      <generator type="TexGenNormalFromHeight"/>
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
    <name>NormalMappedMaterial</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><color>255 0 20 255</color></diffuse>
      <normal><texture>NormalMapped</texture></normal>
    </data>
  </material>
  <material>
    <name>EarthNormalMappedMaterial</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><texture>EarthTexture</texture></diffuse>
      <normal><texture>SphereNormalMapTexture</texture></normal>
    </data>
  </material>
  <object>
    <name>Sphere</name>
    <data>
      <mesh>Sphere</mesh>
      <material>NormalMappedMaterial</material>
      <scale>0.5 0.5 0.5</scale>
      <translation>-0.5 0 0</translation>
    </data>
  </object>
  <object>
    <name>Earth</name>
    <data>
      <mesh>Sphere</mesh>
      <material>EarthNormalMappedMaterial</material>
      <scale>0.5 0.5 0.5</scale>
      <translation>0.5 0 0</translation>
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
