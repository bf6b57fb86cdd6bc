<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): near ≈ far: zPlanes 5.9 5.9000001 (float64-distinct, a float32 ulp apart) -->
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
    </data>
  </material>
  <object>
    <name>Left</name>
    <data>
      <mesh>Ball</mesh>
      <material>A</material>
      <translation>-1.1 0 0</translation>
    </data>
  </object>
  <object>
    <name>Right</name>
    <data>
      <mesh>Ball</mesh>
      <material>B</material>
      <translation>1.1 0 0</translation>
    </data>
  </object>
  <object>
    <name>Key</name>
    <data type="SceneLight">
      <translation>0 1.5 6</translation>
      <intensity>5 5 5</intensity>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <translation>0 0 6</translation>
      <zPlanes>4.9 4.9000001</zPlanes>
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
