<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: a direction dropped from the whole set. Light 0 (the normal) and view 2 are never
     measured, so the Resampler must fill the hole around the normal from the 30-degree ring
     (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="dropped_direction" width="4" height="4" channels="3" seed="18">
    <Albedo pattern="noise" scale="2" colorA="0.6 0.4 0.2" colorB="0.2 0.3 0.5"/>
    <Specular model="ggx" color="0.05" alpha="0.25"/>
    <Output layout="utia" format="exr"/>
    <Views drop="2"><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights drop="0"><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
