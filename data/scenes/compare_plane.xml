<?xml version="1.0" encoding="UTF-8"?>
<!-- The standard comparison scene, part 1 (configs/compare.xml): a plane tilted 20 deg towards the
     camera, the material tiled 2 x 2, under one directional light from the upper left. -->
<Scene width="160" height="160">
  <Camera label="tilted plane" position="0 -2.6 2.3" target="0 0 0" up="0 0 1" fovDeg="42"/>
  <Object type="plane" size="2" tiltDeg="20"/>
  <Mapping tilesU="2" tilesV="2" tiling="repeat"/>
  <Lighting label="directional">
    <Directional direction="40 235" irradiance="1"/>
  </Lighting>
</Scene>
