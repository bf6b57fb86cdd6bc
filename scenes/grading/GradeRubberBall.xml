<?xml version="1.0" encoding="UTF-8"?>
<!-- Grading scene: a black, rough Cook-Torrance ball (diffuse 0: only the specular lobe) lit
     from behind and to the side, so the lobe is seen where the half vector is more than 60°
     from the normal; a rougher, coloured ellipsoid beside it (README: Grading a class). -->
<scene>
  <renderOrigin>world</renderOrigin>
  <background>0.1 0.1 0.12</background>
  <material>
    <name>Rubber</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><color>0 0 0 255</color></diffuse>
      <specular><color>255 240 220 255</color></specular>
      <roughness>0.8</roughness>
    </data>
  </material>
  <material>
    <name>Clay</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><color>40 20 10 255</color></diffuse>
      <specular><color>200 230 255 255</color></specular>
      <roughness>0.95</roughness>
    </data>
  </material>
  <object>
    <name>RubberBall</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Rubber</material>
      <translation>-1.1 0 0</translation>
    </data>
  </object>
  <object>
    <name>ClayEllipsoid</name>
    <data>
      <mesh>Sphere</mesh>
      <material>Clay</material>
      <scale>0.8 1 0.6</scale>
      <rotation>0 30 0</rotation>
      <translation>1.2 0 0</translation>
    </data>
  </object>
  <object>
    <name>BackSide</name>
    <data type="SceneLight">
      <translation>3.2 0.6 -1.6</translation>
      <intensity>50 47 44</intensity>
    </data>
  </object>
  <object>
    <name>OtherSide</name>
    <data type="SceneLight">
      <translation>-4 -0.8 -1.2</translation>
      <intensity>38 41 47</intensity>
    </data>
  </object>
  <object>
    <name>AmbientLight</name>
    <data type="SceneLight">
      <intensity>0.03 0.03 0.03</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <translation>0 0.3 6.5</translation>
      <zPlanes>0.02 100</zPlanes>
      <perspective>0.016 0.012</perspective>
      <exposure>1.2</exposure>
    </data>
  </object>
</scene>
