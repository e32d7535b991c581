<?xml version="1.0" encoding="UTF-8"?>
<!-- A sphere under the procedural sky (generated in code: blue zenith, bright horizon, a sun at
     40 deg elevation, dark ground) approximated by 128 Halton-placed virtual lights (thesis 6.5.1),
     next to the same sphere under one directional light. -->
<Scene width="192" height="192">
  <Camera label="front" position="0 -3.4 1.2" target="0 0 0" up="0 0 1" fovDeg="40"/>
  <Object type="sphere" radius="1"/>
  <Mapping tilesU="4" tilesV="2" tiling="repeat"/>
  <Lighting label="sky">
    <Environment generate="sky" width="64" height="32" lights="128" scale="1"/>
  </Lighting>
  <Lighting label="directional">
    <Directional direction="45 200" irradiance="1"/>
  </Lighting>
</Scene>
