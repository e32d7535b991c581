<?xml version="1.0" encoding="UTF-8"?>
<!-- A flat square of the material seen at 45 deg, tiled 2 x 2, lit by one directional light
     (view 0/0 = along the normal), and a second sub-image with a grazing light at 70 deg.
     Directions are "elevationDeg azimuthDeg" in the world frame (z up, azimuth from +x to +y). -->
<Scene width="256" height="256">
  <Camera label="45 deg" position="0 -2.2 2.2" target="0 0 0" up="0 0 1" fovDeg="45"/>
  <Object type="plane" size="2"/>
  <Mapping tilesU="2" tilesV="2" tiling="repeat"/>
  <Lighting label="light 0 deg">
    <Directional direction="0 0" irradiance="1"/>
  </Lighting>
  <Lighting label="light 70 deg">
    <Directional direction="70 90" irradiance="1"/>
  </Lighting>
</Scene>
