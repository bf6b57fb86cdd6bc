<?xml version="1.0" encoding="UTF-8"?>
<!-- Grading scene: every term of the lit course shaders changes the picture (README: Grading a
     class). Three coloured lights of different intensities, a coloured ambient, exposure 1.6,
     non-uniformly scaled and rotated spheres with constant and textured inputs, and floors
     seen at a grazing angle, lit by low lights behind them (L nearly opposite V: H near N with
     N·V, N·L and V·H all small) and in front of them (H far from N). -->
<scene>
  <renderOrigin>world</renderOrigin>
  <background>0.1 0.12 0.15</background>
  <texture>
    <name>Planet</name>
    <data><generator type="TexGenPlanetColor"><size>128</size></generator></data>
  </texture>
  <texture>
    <name>Grid</name>
    <data><generator type="TexGenUVGrid"><size>64</size></generator></data>
  </texture>
  <texture>
    <name>Checker</name>
    <data><generator type="TexGenCheckerBoard"><size>64</size></generator></data>
  </texture>
  <texture>
    <name>Bumps</name>
    <data><generator type="TexGenNormalFromHeight"><height>TexGenPlanetHeight</height><size>128</size><strength>4</strength></generator></data>
  </texture>
  <texture>
    <name>Discs</name>
    <data><generator type="TexGenSphereNormalMap"><resolution>6</resolution><size>128</size></generator></data>
  </texture>
  <texture>
    <name>Heights</name>
    <data><generator type="TexGenPlanetHeight"><size>128</size></generator></data>
  </texture>
  <texture>
    <name>Terrain</name>
    <data><generator type="TexGenTerrainHeight"><size>64</size></generator></data>
  </texture>
  <material>
    <name>CTPlain</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><color>200 120 60 255</color></diffuse>
      <specular><color>180 200 255 255</color></specular>
      <roughness>0.15</roughness>
    </data>
  </material>
  <material>
    <name>CTTextured</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><texture>Planet</texture></diffuse>
      <specular><texture>Grid</texture></specular>
      <roughness>0.8</roughness>
    </data>
  </material>
  <material>
    <name>PhongPlain</name>
    <data>
      <type>Phong</type>
      <diffuse><color>60 160 220 255</color></diffuse>
      <specular><color>255 220 160 255</color></specular>
      <shininess>1</shininess>
    </data>
  </material>
  <material>
    <name>PhongTextured</name>
    <data>
      <type>Phong</type>
      <diffuse><texture>Checker</texture></diffuse>
      <specular><texture>Grid</texture></specular>
      <shininess>60</shininess>
    </data>
  </material>
  <material>
    <name>NMPlain</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><color>230 200 90 255</color></diffuse>
      <normal><texture>Discs</texture></normal>
      <specular><color>200 255 200 255</color></specular>
      <shininess>1</shininess>
    </data>
  </material>
  <material>
    <name>NMTextured</name>
    <data>
      <type>NormalMapped</type>
      <diffuse><texture>Planet</texture></diffuse>
      <normal><texture>Bumps</texture></normal>
      <specular><texture>Grid</texture></specular>
      <shininess>45</shininess>
    </data>
  </material>
  <material>
    <name>DMPlain</name>
    <data>
      <type>DispMapped</type>
      <diffuse><color>150 220 140 255</color></diffuse>
      <normal><texture>Heights</texture></normal>
      <specular><color>255 255 255 255</color></specular>
      <shininess>1</shininess><dispMagnitude>0.25</dispMagnitude>
    </data>
  </material>
  <material>
    <name>DMTextured</name>
    <data>
      <type>DispMapped</type>
      <diffuse><texture>Planet</texture></diffuse>
      <normal><texture>Terrain</texture></normal>
      <specular><texture>Grid</texture></specular>
      <shininess>20</shininess><dispMagnitude>0.4</dispMagnitude>
    </data>
  </material>
  <object>
    <name>CTEllipsoid</name>
    <data>
      <mesh>Sphere</mesh>
      <material>CTPlain</material>
      <scale>0.7 0.45 0.55</scale>
      <rotation>20 35 10</rotation>
      <translation>-2.4 0.55 0</translation>
    </data>
  </object>
  <object>
    <name>CTBall</name>
    <data>
      <mesh>Sphere</mesh>
      <material>CTTextured</material>
      <scale>0.5 0.62 0.4</scale>
      <rotation>-25 60 0</rotation>
      <translation>-2.4 -0.55 0.3</translation>
    </data>
  </object>
  <object>
    <name>PhongEllipsoid</name>
    <data>
      <mesh>Sphere</mesh>
      <material>PhongPlain</material>
      <scale>0.7 0.45 0.55</scale>
      <rotation>20 35 10</rotation>
      <translation>-0.8 0.55 0</translation>
    </data>
  </object>
  <object>
    <name>PhongBall</name>
    <data>
      <mesh>Sphere</mesh>
      <material>PhongTextured</material>
      <scale>0.5 0.62 0.4</scale>
      <rotation>-25 60 0</rotation>
      <translation>-0.8 -0.55 0.3</translation>
    </data>
  </object>
  <object>
    <name>NMEllipsoid</name>
    <data>
      <mesh>Sphere</mesh>
      <material>NMPlain</material>
      <scale>0.7 0.45 0.55</scale>
      <rotation>20 35 10</rotation>
      <translation>0.8 0.55 0</translation>
    </data>
  </object>
  <object>
    <name>NMBall</name>
    <data>
      <mesh>Sphere</mesh>
      <material>NMTextured</material>
      <scale>0.5 0.62 0.4</scale>
      <rotation>-25 60 0</rotation>
      <translation>0.8 -0.55 0.3</translation>
    </data>
  </object>
  <object>
    <name>DMEllipsoid</name>
    <data>
      <mesh>Sphere</mesh>
      <material>DMPlain</material>
      <scale>0.7 0.45 0.55</scale>
      <rotation>20 35 10</rotation>
      <translation>2.4 0.55 0</translation>
    </data>
  </object>
  <object>
    <name>DMBall</name>
    <data>
      <mesh>Sphere</mesh>
      <material>DMTextured</material>
      <scale>0.5 0.62 0.4</scale>
      <rotation>-25 60 0</rotation>
      <translation>2.4 -0.55 0.3</translation>
    </data>
  </object>
  <object>
    <name>FloorCT</name>
    <data>
      <mesh>Plane</mesh>
      <material>CTTextured</material>
      <scale>0.8 2.5 0.75</scale>
      <translation>-0.8 -1.3 -0.75</translation>
    </data>
  </object>
  <object>
    <name>FloorPhong</name>
    <data>
      <mesh>Plane</mesh>
      <material>PhongTextured</material>
      <scale>0.8 2.5 0.75</scale>
      <translation>0.8 -1.3 -0.75</translation>
    </data>
  </object>
  <object>
    <name>FloorNM</name>
    <data>
      <mesh>Plane</mesh>
      <material>NMTextured</material>
      <scale>0.8 2.5 0.75</scale>
      <translation>-0.8 -1.3 0.75</translation>
    </data>
  </object>
  <object>
    <name>FloorDM</name>
    <data>
      <mesh>Plane</mesh>
      <material>DMPlain</material>
      <scale>0.8 2.5 0.75</scale>
      <translation>0.8 -1.3 0.75</translation>
    </data>
  </object>
  <object>
    <name>Warm</name>
    <data type="SceneLight">
      <translation>3 4 5</translation>
      <intensity>9 5 2</intensity>
    </data>
  </object>
  <object>
    <name>Rim</name>
    <data type="SceneLight">
      <translation>-1 2.5 -4</translation>
      <intensity>6 9 12</intensity>
    </data>
  </object>
  <object>
    <name>Near</name>
    <data type="SceneLight">
      <translation>0 -0.95 0</translation>
      <intensity>0.03 0.02 0.04</intensity>
    </data>
  </object>
  <object>
    <name>LowBehind</name>
    <data type="SceneLight">
      <translation>-0.4 -1.15 -9</translation>
      <intensity>16 14 12</intensity>
    </data>
  </object>
  <object>
    <name>LowFront</name>
    <data type="SceneLight">
      <translation>-0.8 -1.05 2.2</translation>
      <intensity>1.2 1.5 1.8</intensity>
    </data>
  </object>
  <object>
    <name>AmbientLight</name>
    <data type="SceneLight">
      <intensity>0.07 0.05 0.03</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <rotation>-3 0 0</rotation>
      <translation>0 0.4 7.5</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.016 0.012</perspective>
      <exposure>1.6</exposure>
    </data>
  </object>
</scene>
