<?xml version="1.0" encoding="UTF-8"?>
<!-- Previewer: an onionBTF on a sphere under the procedural sky and under a directional light
     (scenes/sphere_env.xml). Usage: previewer previewer_sphere_env.xml IN.onionBTF OUT_PREFIX -->
<BTFCut version="1.0">
  <Previewer>
    <!-- angular: nearest | multilinear over (view azimuth, view elevation, alpha, beta);
         fadeAboveDeg: auto = 75 (the last measured light ring of the 81-direction data sets) -->
    <Sampler type="onionBTF" file="BTFCUT_ARG1" spatial="bilinear" angular="multilinear" fadeAboveDeg="auto"/>
    <Rasterizer type="scene">
      <Scene src="../scenes/sphere_env.xml"/>
    </Rasterizer>
    <Output png="BTFCUT_ARG2.png" exr="BTFCUT_ARG2.exr" exposure="0" columns="2"/>
  </Previewer>
</BTFCut>
