<scene>
  <texture><name>T</name><data><file>xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.png</file></data></texture>
  <material><name>M</name><data><diffuse><texture>T</texture></diffuse></data></material>
  <object><name>O</name><data><mesh>Sphere</mesh><material>M</material></data></object>
  <object><name>Cam</name><data type="SceneCamera"/></object>
</scene>
