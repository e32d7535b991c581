<!-- A material sampled like the Bonn UBO2014 database: 151 view x 151 light directions of the
     dome (ten rings, 0..75 degrees), HDR. Written as one Bonn file, not images:
       synthesizer data/materials/ubo2014_dome.xml --bonn dfmf OUT.btf   (or --bonn bdi)
       preprocessor data/configs/preprocess_bonn.xml OUT.btf OUT.tempBTF
     Format: docs/formats.md ("Bonn BTF files"), docs/synthesizer.md. -->
<BTFCut version="1.0">
  <Material name="ubo2014_dome" width="16" height="16" channels="3" seed="3">
    <Albedo pattern="noise" scale="6" colorA="0.25 0.35 0.45" colorB="0.75 0.6 0.5"/>
    <Specular model="ggx" color="0.05" alphaX="0.25" alphaY="0.25" fresnel="true"/>
    <Output layout="utia" format="exr" intensity="2"/>
    <Views preset="ubo151"/>
    <Lights preset="ubo151"/>
  </Material>
</BTFCut>
