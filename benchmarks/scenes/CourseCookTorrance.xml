<?xml version="1.0" encoding="UTF-8"?>
<!-- The course's TestSceneCookTorrance with the course's own values (two r=0.5 spheres at x=±0.5,
     light markers scaled 0.1, MeshGenSphere 120x80 everywhere): the benchmarks' scene. -->
<scene>
  <texture>
    <name>EarthTexture</name>
    <data><generator type="TexGenPlanetColor"/></data>
  </texture>

  <material>
    <name>CookTorranceMaterial</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><color>30 130 255 255</color></diffuse>
      <specular><color>255 255 255 255</color></specular>
      <roughness>0.3</roughness>
    </data>
  </material>
  <material>
    <name>RedPhong</name>
    <data>
      <type>Phong</type>
      <diffuse><color>255 0 20 255</color></diffuse>
      <specular><color>255 255 255 255</color></specular>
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
    <name>CookTorranceSphere</name>
    <data>
      <mesh>Sphere</mesh>
      <material>CookTorranceMaterial</material>
      <scale>0.5 0.5 0.5</scale>
      <translation>-0.5 0 0</translation>
    </data>
  </object>
  <object>
    <name>RedSphere</name>
    <data>
      <mesh>Sphere</mesh>
      <material>RedPhong</material>
      <scale>0.5 0.5 0.5</scale>
      <translation>0.5 0 0</translation>
    </data>
  </object>

  <object>
    <name>Light1</name>
    <data type="SceneLight">
      <mesh>Sphere</mesh>
      <material>LightMarker</material>
      <scale>0.1 0.1 0.1</scale>
      <translation>0.75 1.5 0</translation>
      <intensity>1 1 1</intensity>
    </data>
  </object>
  <object>
    <name>Light2</name>
    <data type="SceneLight">
      <mesh>Sphere</mesh>
      <material>LightMarker</material>
      <scale>0.1 0.1 0.1</scale>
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
