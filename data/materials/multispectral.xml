<!-- Five spectral bands (about 450, 500, 550, 600, 650 nm) in UTIA-layout OpenEXR; the albedo
     spectra are per channel. -->
<BTFCut version="1.0">
  <Material name="multispectral" width="32" height="32" channels="5" seed="17">
    <Albedo pattern="tiles" scale="8" grout="1" colorA="0.10 0.20 0.45 0.70 0.75" colorB="0.6 0.6 0.6 0.6 0.6"/>
    <HeightField pattern="tiles" scale="8" amplitude="1" shadows="true"/>
    <Specular model="ggx" color="0.04" alpha="0.2"/>
    <Output layout="utia" format="exr" channelNames="450nm 500nm 550nm 600nm 650nm"/>
  </Material>
</BTFCut>
