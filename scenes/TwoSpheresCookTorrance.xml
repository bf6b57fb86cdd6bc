<?xml version="1.0" encoding="UTF-8"?>
<!-- Two large spheres (radius 1 at x = ±1.2): left a blue Cook-Torrance sphere of roughness
     0.3, right red Blinn-Phong.  The package's own scene, not the course's (that is
     TestSceneCookTorrance.xml).  EarthTexture is declared but unused: it is never decoded. -->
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
      <translation>-1.2 0 0</translation>
    </data>
  </object>
  <object>
    <name>RedSphere</name>
    <data>
      <mesh>Sphere</mesh>
      <material>RedPhong</material>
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
