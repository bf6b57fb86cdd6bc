<?xml version="1.0" encoding="UTF-8"?>
<!-- A lamp just above each plate, seen from a camera 40,000 away (an orthographic view from
     above; positions relative to the eye, the default). A light nearer a point than 1e-5 of
     their distances from the eye lights nothing there (the shaders' r² guard,
     docs/stability.md), so at this distance each lamp leaves a dark disc of radius ≈ 0.45 in
     its bright ring. Not a grading scene: a correct course shader without the guard lights the
     disc, so grading on it would mark correct work wrong; tests/test_grade_checks.py shows on
     it what the mutants of the guard do (scripts/grading_mutants.py: "guard only"). -->
<scene>
  <background>0.05 0.05 0.08</background>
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
    <name>PlateCT</name>
    <data>
      <mesh>Plane</mesh>
      <material>CTPlain</material>
      <scale>0.9 1 0.9</scale>
      <translation>-3 0 0</translation>
    </data>
  </object>
  <object>
    <name>LampCT</name>
    <data type="SceneLight">
      <translation>-2.9 0.35 0.05</translation>
      <intensity>0.3 0.25 0.35</intensity>
    </data>
  </object>
  <object>
    <name>PlatePhong</name>
    <data>
      <mesh>Plane</mesh>
      <material>PhongPlain</material>
      <scale>0.9 1 0.9</scale>
      <translation>-1 0 0</translation>
    </data>
  </object>
  <object>
    <name>LampPhong</name>
    <data type="SceneLight">
      <translation>-0.9 0.35 0.05</translation>
      <intensity>0.3 0.25 0.35</intensity>
    </data>
  </object>
  <object>
    <name>PlateNM</name>
    <data>
      <mesh>Plane</mesh>
      <material>NMPlain</material>
      <scale>0.9 1 0.9</scale>
      <translation>1 0 0</translation>
    </data>
  </object>
  <object>
    <name>LampNM</name>
    <data type="SceneLight">
      <translation>1.1 0.35 0.05</translation>
      <intensity>0.3 0.25 0.35</intensity>
    </data>
  </object>
  <object>
    <name>PlateDM</name>
    <data>
      <mesh>Plane</mesh>
      <material>DMPlain</material>
      <scale>0.9 1 0.9</scale>
      <translation>3 0 0</translation>
    </data>
  </object>
  <object>
    <name>LampDM</name>
    <data type="SceneLight">
      <translation>3.1 0.35 0.05</translation>
      <intensity>0.3 0.25 0.35</intensity>
    </data>
  </object>
  <object>
    <name>AmbientLight</name>
    <data type="SceneLight">
      <intensity>0.05 0.04 0.06</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <rotation>-90 0 0</rotation>
      <translation>0 40000 0</translation>
      <zPlanes>20000 60000</zPlanes>
      <orthographic>8.4 6.3</orthographic>
      <exposure>1.3</exposure>
    </data>
  </object>
</scene>
