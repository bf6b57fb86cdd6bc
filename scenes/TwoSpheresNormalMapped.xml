<?xml version="1.0" encoding="UTF-8"?>
<!-- Two large spheres (radius 1 at x = ±1.2): left red with the generated disc normal map
     (TexGenSphereNormalMap, object space), right the planet colour map with the object-space
     normal map derived from the planet height map (TexGenNormalFromHeight, space sphere).
     The package's own scene, not the course's (that is TestSceneNormalMapped.xml). -->
<scene>
  <texture>
    <name>DiscNormals</name>
    <data><generator type="TexGenSphereNormalMap"/></data>
  </texture>
  <texture>
    <name>EarthTexture</name>
    <data><generator type="TexGenPlanetColor"/></data>
  </texture>
  <texture>
    <name>EarthNormals</name>
    <data>
      <generator type="TexGenNormalFromHeight">
        <height>TexGenPlanetHeight</height>
        <space>sphere</space>
      </generator>
    </data>
  </texture>

  <material>
    <name>RedBumps</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><color>255 0 20 255</color></diffuse>
      <normal><texture>DiscNormals</texture></normal>
      <specular><color>255 255 255 255</color></specular>
      <shininess>50</shininess>
    </data>
  </material>
  <material>
    <name>EarthBumps</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><texture>EarthTexture</texture></diffuse>
      <normal><texture>EarthNormals</texture></normal>
      <specular><color>128 128 128 255</color></specular>
      <shininess>50</shininess>
    </data>
  </material>
  <material>
    <name>LightMarker</name>
    <data>
      <type>Ambient</type>
      <diffuse><color>255 255 255 255</color></diffuse>
    </data>
  </material>

  <object>
    <name>RedSphere</name>
    <data>
      <mesh>Sphere</mesh>
      <material>RedBumps</material>
      <translation>-1.2 0 0</translation>
    </data>
  </object>
  <object>
    <name>Earth</name>
    <data>
      <mesh>Sphere</mesh>
      <material>EarthBumps</material>
      <translation>1.2 0 0</translation>
    </data>
  </object>

  <object>
    <name>Light1</name>
    <data type="SceneLight">
      <mesh>Sphere</mesh>
      <material>LightMarker</material>
      <scale>0.05 0.05 0.05</scale>
      <translation>0.75 1.5 0</translation>
      <intensity>1 1 1</intensity>
    </data>
  </object>
  <object>
    <name>Light2</name>
    <data type="SceneLight">
      <mesh>Sphere</mesh>
      <material>LightMarker</material>
      <scale>0.05 0.05 0.05</scale>
      <translation>-0.75 -1.5 2</translation>
      <intensity>1 1 1</intensity>
    </data>
  </object>
  <object>
    <name>Ambient</name>
    <data type="cs4620.scene.SceneLight">
      <intensity>0.05 0.05 0.05</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>

  <background>0.6 0.8 0.9</background>

  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <translation>0 0 10</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.01 0.01</perspective>
      <exposure>2</exposure>
    </data>
  </object>
</scene>
