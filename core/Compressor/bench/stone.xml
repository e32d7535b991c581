<!-- Benchmark material without spatial period (docs/compressor.md, "Candidate index"): noise albedo
     and height field, so that a larger material brings new texels instead of repeating the weave
     of the default material. The benchmark scripts substitute width and height. -->
<BTFCut version="1.0">
  <Material name="stone" width="64" height="64" channels="3" seed="7">
    <Albedo pattern="noise" scale="6" octaves="3" colorA="0.55 0.45 0.35" colorB="0.20 0.22 0.30"/>
    <HeightField pattern="noise" scale="6" octaves="3" amplitude="1.5" parallax="true" masking="true"
                 shadows="true" normals="true"/>
    <Specular model="ggx" color="0.04" alphaX="0.25" alphaY="0.25" rotation="0" fresnel="true"/>
    <Subsurface radius="1.5" fraction="0.35"/>
    <Output layout="ubo2003" format="jpg" gamma="2.2" intensity="1.6"/>
    <Views preset="ubo81"/>
    <Lights preset="ubo81"/>
  </Material>
</BTFCut>
