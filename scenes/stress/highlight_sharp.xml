<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress case (docs/stability.md): the stiff regime in a render: a mirror-like Cook-Torrance plane (roughness 1e-3), the light placed so that pixel (32, 24) at 64x48 sees the half vector at θh = 1.5e-3 = 1.5 m from the normal, on the flank of the Beckmann peak (D ≈ 1e5) -->
<scene>
  <mesh>
    <name>Ball</name>
    <data><generator type="MeshGenSphere"/><divLongitude>32</divLongitude><divLatitude>24</divLatitude></data>
  </mesh>
  <material>
    <name>A</name>
    <data>
      <type>CookTorrance</type>
      <diffuse><color>20 20 20 255</color></diffuse>
      <roughness>1e-3</roughness>
    </data>
  </material>
  <object>
    <name>Floor</name>
    <data>
      <mesh>Plane</mesh>
      <material>A</material>
      <scale>4 1 4</scale>
    </data>
  </object>
  <object>
    <name>Key</name>
    <data type="SceneLight">
      <translation>0.0741014 2.5920056 -7.4657554</translation>
      <intensity>50 50 50</intensity>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <rotation>-18.435 0 0</rotation>
      <translation>0 2 6</translation>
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
