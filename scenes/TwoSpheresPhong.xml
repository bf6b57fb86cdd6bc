<?xml version="1.0" encoding="UTF-8"?>
<!-- Two large spheres (radius 1 at x = ±1.2, light markers of radius 0.05, ambient 0.05):
     left the planet colour map, grey specular; right red Blinn-Phong.  The package's own scene,
     not the course's (that is TestScenePhong.xml); the pixel tests check it analytically. -->
<scene>
  <texture>
    <name>EarthTexture</name>
    <data><generator type="TexGenPlanetColor"/></data>
  </texture>

  <material>
    <name>EarthPhong</name>
    <data>
      <type>Phong</type>
      <diffuse><texture>EarthTexture</texture></diffuse>
      <specular><color>128 128 128 255</color></specular>
      <shininess>50</shininess>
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
    <name>Earth</name>
    <data>
      <mesh>Sphere</mesh>
      <material>EarthPhong</material>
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
