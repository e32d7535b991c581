<?xml version="1.0" encoding="UTF-8"?>
<!-- Previewer without data: the analytic checker material (white/quarter Lambertian squares,
     foreshortening included) on the sphere scene, to check geometry, mapping and lighting.
     mode: texture | normal | view | light | elevations | onion | lambert | checker
     Usage: previewer previewer_debug.xml OUT_PREFIX -->
<BTFCut version="1.0">
  <Previewer>
    <Sampler type="debug" mode="checker" textureWidth="64" textureHeight="64" checkerSize="8"/>
    <Rasterizer type="scene">
      <Scene src="../scenes/sphere_env.xml"/>
    </Rasterizer>
    <Output png="BTFCUT_ARG1.png" exr="BTFCUT_ARG1.exr" exposure="0" columns="2"/>
  </Previewer>
</BTFCut>
