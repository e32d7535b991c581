<!-- The default material's weave with azimuthal symmetry (the modifiers' evaluation,
     docs/compressor.md "Modifiers"): warp and weft of one colour and an isotropic GGX lobe, so
     that a warp texel's BRDF is a weft texel's turned by 90 degrees about the normal and the
     weave is mirror-symmetric; 16x16 texels, 81 views x 81 lights. -->
<BTFCut version="1.0">
  <Material name="isotropic_weave" width="16" height="16" channels="3" seed="1">
    <Albedo pattern="weave" scale="8" colorA="0.62 0.36 0.20" colorB="0.62 0.36 0.20"/>
    <HeightField pattern="weave" scale="8" amplitude="1.5" parallax="true" masking="true"
                 shadows="true" normals="true"/>
    <Specular model="ggx" color="0.05" alpha="0.25" fresnel="true"/>
    <Subsurface radius="1.5" fraction="0.35"/>
    <Output layout="ubo2003" format="jpg" gamma="2.2" intensity="1.6"/>
    <Views preset="ubo81"/>
    <Lights preset="ubo81"/>
  </Material>
</BTFCut>
