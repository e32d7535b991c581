<?xml version="1.0" encoding="UTF-8"?>
<!-- Previewer: one texel's full angular data as the file stores it (rows = measured views,
     columns = measured lights, 4x4 pixels per sample), for texels (0, 0) and (1, 1).
     Usage: previewer previewer_texel.xml IN.tempBTF OUT_PREFIX -->
<BTFCut version="1.0">
  <Previewer>
    <Sampler type="tempBTF" file="BTFCUT_ARG1" spatial="nearest" directions="nearest"/>
    <Rasterizer type="pattern" kind="angular" file="BTFCUT_ARG1" cellSize="4">
      <Texel x="0" y="0"/>
      <Texel x="1" y="1"/>
    </Rasterizer>
    <Output png="BTFCUT_ARG2.png" exr="BTFCUT_ARG2.exr" exposure="0" columns="1"/>
  </Previewer>
</BTFCut>
