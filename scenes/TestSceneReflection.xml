<?xml version="1.0" encoding="UTF-8"?>
<!-- The course's environment-mapping scene: a mirror teapot inside a sky box.
     Where a file named in <file> is not found (scene folder, asset path, working
     directory), the <generator> beside it stands in for it (README: The scenes). -->
<scene>
  <cubemap>
    <name>EnvMap</name>
    <data>
      <file>data/textures/Envir/LancellottiChapel/</file>
      <generator type="CubeGenSky"/>
    </data>
  </cubemap>
  <mesh>
    <name>Teapot.obj</name>
    <data>
      <file>data/meshes/teapot.obj</file>
      <generator type="MeshGenTeapot"/>
    </data>
  </mesh>
  <mesh>
    <name>SkyBox.obj</name>
    <data>
      <file>data/meshes/skybox.obj</file>
      <generator type="MeshGenSkyBox"/>
    </data>
  </mesh>
  <material>
    <name>Mirror</name>
    <data>
      <type>ReflectionMap</type>
    </data>
  </material>
  <material>
    <name>EnvironmentLight</name>
    <data>
      <type>Environment</type>
    </data>
  </material>
  <object>
    <name>Teapot</name>
    <data>
      <mesh>Teapot.obj</mesh>
      <material>Mirror</material>
    </data>
  </object>
  <object>
    <name>SkyBox</name>
    <data>
      <mesh>SkyBox.obj</mesh>
      <material>EnvironmentLight</material>
    </data>
  </object>
  <object>
    <name>Camera</name>
    <data type="SceneCamera">
      <rotation>-30 0 0</rotation>
      <translation>0 7 10</translation>
      <zPlanes>0.02 1000</zPlanes>
      <perspective>0.01 0.01</perspective>
      <exposure>1</exposure>
    </data>
  </object>
</scene>
