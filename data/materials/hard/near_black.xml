<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: near-black. Radiance about 1e-6 (light intensity 1e-5): below the smallest normal
     half float (6.1e-5), so the f16 tempBTF holds subnormals, and every quality measure divides
     by a tiny signal (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="near_black" width="4" height="4" channels="3" seed="12">
    <Albedo pattern="noise" scale="2" colorA="0.5 0.4 0.3" colorB="0.1 0.2 0.3"/>
    <Specular model="ggx" color="0.04" alpha="0.2"/>
    <Output layout="utia" format="exr" intensity="1e-5"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
