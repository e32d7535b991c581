<!-- ATRIUM HDR: linear Radiance .hdr images spanning about 1e-4 .. 1e4 (sharp specular peaks over a
     dark, shadowed diffuse base, light scaled by intensity). -->
<BTFCut version="1.0">
  <Material name="hdr_atrium" width="32" height="32" channels="3" seed="5">
    <Albedo pattern="noise" scale="8" colorA="0.6 0.5 0.4" colorB="0.002 0.002 0.002"/>
    <HeightField pattern="noise" scale="8" amplitude="1" shadows="true"/>
    <Specular model="ggx" color="0.95" alpha="0.01" fresnel="true"/>
    <Output layout="atrium" format="hdr" intensity="4"/>
  </Material>
</BTFCut>
