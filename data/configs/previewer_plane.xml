<?xml version="1.0" encoding="UTF-8"?>
<!-- Previewer: a tempBTF on a plane (scenes/plane.xml). Usage:
       previewer previewer_plane.xml IN.tempBTF OUT_PREFIX      -> OUT_PREFIX.png, OUT_PREFIX.exr
     For an onionBTF use type="onionBTF" (angular="nearest|multilinear" instead of directions). -->
<BTFCut version="1.0">
  <Previewer>
    <!-- spatial:        nearest (4D) | bilinear (6D, between texel centres)
         directions:     nearest | shepard (k nearest measured directions, Franke-Little weights)
         foreshortening: included (measured BTFs: the data contain cos(theta_i)) | excluded
         fadeAboveDeg:   auto (highest measured light elevation) or degrees: lights above it are
                         scaled by cos(theta_i)/cos(fade), so they fade out at the horizon
         memory:         the whole BTF is held as floats; refuse files larger than this -->
    <Sampler type="tempBTF" file="BTFCUT_ARG1" spatial="bilinear" directions="shepard" neighbours="3"
             foreshortening="included" fadeAboveDeg="auto" memory="4GiB"/>
    <Rasterizer type="scene">
      <Scene src="../scenes/plane.xml"/>
    </Rasterizer>
    <!-- PNG: sRGB(clamp(linear * 2^exposure)); EXR: linear float, every channel. -->
    <Output png="BTFCUT_ARG2.png" exr="BTFCUT_ARG2.exr" exposure="1" columns="2"/>
    <Render threads="2" batch="4096"/>
  </Previewer>
</BTFCut>
