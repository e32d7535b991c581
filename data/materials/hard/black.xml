<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: black in 8 bits. A dark material (light intensity 1e-6) stored as UBO2003 JPEGs:
     every stored value rounds to 0 of 255, so the tempBTF is exactly zero and every
     relative measure is 0 / 0 unless guarded (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="black" width="4" height="4" channels="3" seed="19">
    <Albedo pattern="noise" scale="2" colorA="0.5 0.4 0.3" colorB="0.1 0.2 0.3"/>
    <Output layout="ubo2003" format="jpg" intensity="1e-6"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
  </Material>
</BTFCut>
