<?xml version="1.0" encoding="UTF-8"?>
<!-- The standard comparison scene, part 2 (configs/compare.xml): a sphere under one directional
     light and under the procedural sky (64 Halton-placed virtual lights, thesis 6.5.1). -->
<Scene width="160" height="160">
  <Camera label="sphere" position="0 -3.4 1.2" target="0 0 0" up="0 0 1" fovDeg="40"/>
  <Object type="sphere" radius="1"/>
  <Mapping tilesU="4" tilesV="2" tiling="repeat"/>
  <Lighting label="directional">
    <Directional direction="45 200" irradiance="1"/>
  </Lighting>
  <Lighting label="sky">
    <Environment generate="sky" width="64" height="32" lights="64" scale="1"/>
  </Lighting>
</Scene>
