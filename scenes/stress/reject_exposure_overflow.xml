<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): rejected at load: exposure × intensity above 1e14 (float32 could overflow) -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <material>
    <name>A</name>
    <data>
      <type>CookTorrance</type>
    </data>
  </material>
  <object>
    <name>Ball</name>
    <data>
      <mesh>Ball</mesh>
      <material>A</material>
    </data>
  </object>
  <object>
    <name>Key</name>
    <data type="SceneLight">
      <translation>0 1.5 6</translation>
      <intensity>1e6 1e6 1e6</intensity>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <translation>0 0 6</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.01 0.01</perspective>
      <exposure>1e12</exposure>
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
