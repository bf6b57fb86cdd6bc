<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): L = −V (H undefined): a plane facing the camera, the light straight behind it on the camera axis; Cook-Torrance and Phong halves -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <material>
    <name>A</name>
    <data>
      <type>CookTorrance</type>
      <roughness>1e-3</roughness>
    </data>
  </material>
  <material>
    <name>B</name>
    <data>
      <type>Phong</type>
      <shininess>1e4</shininess>
    </data>
  </material>
  <object>
    <name>PlaneA</name>
    <data>
      <mesh>Plane</mesh>
      <material>A</material>
      <rotation>90 0 0</rotation>
      <translation>-1 0 0</translation>
    </data>
  </object>
  <object>
    <name>PlaneB</name>
    <data>
      <mesh>Plane</mesh>
      <material>B</material>
      <rotation>90 0 0</rotation>
      <translation>1 0 0</translation>
    </data>
  </object>
  <object>
    <name>Behind</name>
    <data type="SceneLight">
      <translation>0 0 -6</translation>
      <intensity>5 5 5</intensity>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <translation>0 0 6</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.01 0.01</perspective>
      <exposure>2</exposure>
    </data>
  </object>
  <object>
    <name>Ambient</name>
    <data type="SceneLight">
      <intensity>0.05 0.05 0.05</intensity>
      <isAmbient>true</isAmbient>
    </data>
  </object>
</scene>
