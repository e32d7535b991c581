<?xml version="1.0" encoding="UTF-8"?>
<!-- A cylinder (side only) and a tilted plane are the other analytic objects; this one shows the
     cylinder under two directional lights in one sub-image. -->
<Scene width="192" height="192">
  <Camera label="side" position="0 -4 1.5" target="0 0 0" up="0 0 1" fovDeg="40"/>
  <Object type="cylinder" radius="0.8" height="2"/>
  <Mapping tilesU="3" tilesV="1" tiling="repeat"/>
  <Lighting label="two lights">
    <Directional direction="60 240" irradiance="0.7"/>
    <Directional direction="30 300" irradiance="0.5" color="1 0.8 0.6"/>
  </Lighting>
</Scene>
