<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: one constant colour. Black albedo and a constant emission: every texel, view,
     light and channel ratio is the same, so every variance the Compressor and the SSIM see is
     exactly zero (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="constant" width="4" height="4" channels="3" seed="14">
    <Albedo pattern="constant" colorA="0"/>
    <Emission color="0.5 0.35 0.2"/>
    <Output layout="utia" format="exr"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
