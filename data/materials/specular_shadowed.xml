<!-- Brushed-metal-like: anisotropic GGX (rough across x, smooth along it) on raised tiles that cast
     shadows under grazing lights. UBO2003 layout. -->
<BTFCut version="1.0">
  <Material name="specular_shadowed" width="32" height="32" channels="3" seed="3">
    <Albedo pattern="tiles" scale="8" grout="1" colorA="0.25 0.22 0.20" colorB="0.05 0.05 0.05"/>
    <HeightField pattern="tiles" scale="8" amplitude="2" parallax="true" masking="true" shadows="true"/>
    <Specular model="ggx" color="0.90 0.75 0.45" alphaX="0.08" alphaY="0.35" rotation="30" fresnel="true"/>
    <Output layout="ubo2003" format="jpg"/>
  </Material>
</BTFCut>
