<!-- UTIA layout, linear float OpenEXR in CIE XYZ (channels X, Y, Z; sRGB/Rec.709 D65 matrix). -->
<BTFCut version="1.0">
  <Material name="utia_exr_xyz" width="32" height="32" channels="3" seed="13">
    <Albedo pattern="weave" scale="8" colorA="0.6 0.6 0.55" colorB="0.5 0.1 0.1"/>
    <HeightField pattern="weave" scale="8" amplitude="1" masking="true" shadows="true"/>
    <Specular model="ggx" color="0.04" alphaX="0.2" alphaY="0.5"/>
    <Subsurface radius="2" fraction="0.5"/>
    <Output layout="utia" format="exr" colorSpace="xyz"/>
  </Material>
</BTFCut>
