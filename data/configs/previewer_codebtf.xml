<?xml version="1.0" encoding="UTF-8"?>
<!-- Previewer: a codeBTF decoded through the Evaluator, on the sphere under the procedural sky and
     under a directional light (scenes/sphere_env.xml). Usage:
       previewer previewer_codebtf.xml IN.codeBTF OUT_PREFIX [--platform P --device D] -->
<BTFCut version="1.0">
  <Previewer>
    <!-- interpolation: nearest | 4d (angular multilinear, nearest texel) | 6d (and bilinear texels);
         backend: auto | opencl | cpu; platform/device as --platform/--device (which win);
         fadeAboveDeg: auto = 75 deg, as for onionBTF -->
    <Sampler type="codeBTF" file="BTFCUT_ARG1" interpolation="4d" backend="auto" fadeAboveDeg="auto"/>
    <Rasterizer type="scene">
      <Scene src="../scenes/sphere_env.xml"/>
    </Rasterizer>
    <Output png="BTFCUT_ARG2.png" exr="BTFCUT_ARG2.exr" exposure="0" columns="2"/>
    <Render threads="2" batch="65536"/>
  </Previewer>
</BTFCut>
