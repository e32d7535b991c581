<!-- Non-periodic, rough, with cast shadows, LDR (UBO2003 JPEGs): fine multi-octave value noise for
     albedo and height (no tile, no period), a brightness drift across the sample and a roughness
     that varies from texel to texel, so no two texels are alike and their statistics drift. The
     counterpart of the weave for MLVQ-vs-PCA measurements (docs/accuracy-vs-time.md). -->
<BTFCut version="1.0">
  <Material name="stone_rough" width="64" height="64" channels="3" seed="11">
    <Albedo pattern="noise" scale="3" octaves="5" colorA="0.62 0.55 0.46" colorB="0.10 0.15 0.26" drift="0.3"/>
    <HeightField pattern="noise" scale="4" octaves="4" amplitude="1.5" parallax="true" masking="true"
                 shadows="true" normals="true"/>
    <Specular model="ggx" color="0.04" alpha="0.35" fresnel="true" roughnessVariation="0.5" roughnessScale="5"/>
    <Subsurface radius="1.0" fraction="0.2"/>
    <Output layout="ubo2003" format="jpg" gamma="2.2" intensity="1.6"/>
    <Views preset="ubo81"/>
    <Lights preset="ubo81"/>
  </Material>
</BTFCut>
