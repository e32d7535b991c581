<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: one texel (a 1 x 1 material): every spatial window, codebook and tiling has a
     single element (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="one_texel" width="1" height="1" channels="3" seed="15">
    <Albedo pattern="constant" colorA="0.6 0.4 0.2"/>
    <Specular model="ggx" color="0.08" alphaX="0.15" alphaY="0.4"/>
    <Output layout="utia" format="exr"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
