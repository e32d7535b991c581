<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: light only at grazing angles (80, 85, 89 degrees from the normal). Irradiance is
     cos(80..89) = 0.17..0.017 of normal incidence, shadows of the height field cover most of the
     surface, and every light below 80 degrees is outside the measurement (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="grazing" width="4" height="4" channels="3" seed="11">
    <Albedo pattern="noise" scale="2" colorA="0.7 0.5 0.3" colorB="0.2 0.3 0.6"/>
    <HeightField pattern="noise" scale="2" amplitude="0.5" shadows="true"/>
    <Specular model="ggx" color="0.05" alpha="0.3"/>
    <Output layout="utia" format="exr"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="80" count="6"/><Ring elevation="85" count="6" azimuthOffset="30"/><Ring elevation="89" count="6"/></Lights>
  </Material>
</BTFCut>
