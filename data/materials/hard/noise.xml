<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: pure noise. Black albedo, emission 0.5 and Gaussian noise of sigma 0.1 drawn anew
     for every sample: nothing in the data is correlated, so nothing should compress well
     (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="noise" width="2" height="2" channels="3" seed="16">
    <Albedo pattern="constant" colorA="0"/>
    <Emission color="0.5"/>
    <Output layout="utia" format="exr"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
    <Defects noise="0.1" noiseSeed="5"/>
  </Material>
</BTFCut>
