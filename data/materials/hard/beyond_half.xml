<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: HDR beyond the half-float range. Albedo mixed geometrically between 1e-2 and 1e6,
     intensity pi: radiance up to 1e6, above 65504, the largest half float, in which the
     Preprocessor stores float sets by default. It must refuse them (naming the file and the
     sample) unless told to keep f32 (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="beyond_half" width="4" height="4" channels="3" seed="20">
    <Albedo pattern="noise" scale="1" octaves="1" mix="log" colorA="1e-2" colorB="1e6"/>
    <Output layout="utia" format="exr" intensity="3.14159265"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
