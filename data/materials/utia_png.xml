<!-- UTIA layout, 8-bit sRGB PNG: noisy albedo, isotropic GGX plus a Lafortune retro-reflective lobe. -->
<BTFCut version="1.0">
  <Material name="utia_png" width="32" height="32" channels="3" seed="11">
    <Albedo pattern="noise" scale="4" octaves="2" colorA="0.55 0.60 0.40" colorB="0.15 0.25 0.10"/>
    <HeightField pattern="noise" scale="6" amplitude="0.8" shadows="true"/>
    <Specular model="ggx" color="0.04" alpha="0.25"/>
    <Specular model="lafortune" color="0.3" cx="1" cy="1" cz="1" exponent="8"/>
    <Output layout="utia" format="png"/>
  </Material>
</BTFCut>
