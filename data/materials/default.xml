<!-- The README's main job: a small but visually rich woven material in the UBO2003 layout,
     32x32 texels, 81 views x 81 lights = 6561 JPEGs. Format: docs/synthesizer.md. -->
<BTFCut version="1.0">
  <Material name="default" width="16" height="16" channels="3" seed="1">
    <Albedo pattern="weave" scale="8" colorA="0.72 0.30 0.16" colorB="0.18 0.32 0.62"/>
    <HeightField pattern="weave" scale="8" amplitude="1.5" parallax="true" masking="true"
                 shadows="true" normals="true"/>
    <Specular model="ggx" color="0.05" alphaX="0.12" alphaY="0.45" rotation="0" fresnel="true"/>
    <Subsurface radius="1.5" fraction="0.35"/>
    <Output layout="ubo2003" format="jpg" gamma="2.2" intensity="1.6"/>
    <Views preset="ubo81"/>
    <Lights preset="ubo81"/>
  </Material>
</BTFCut>
