<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: HDR over 1e-4 .. 1e4. Albedo mixed geometrically between 1e-4 and 1e4 (mix="log",
     one noise cell per texel), intensity pi so that radiance = albedo cos(light elevation): eight
     decades in one material, ATRIUM layout (Radiance RGBE) (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="hdr_range" width="4" height="4" channels="3" seed="13">
    <Albedo pattern="noise" scale="1" octaves="1" mix="log" colorA="1e-4" colorB="1e4"/>
    <Output layout="atrium" format="hdr" intensity="3.14159265"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
