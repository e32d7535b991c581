<!-- Diffuse-dominant: value-noise albedo on a gentle noise height field, UBO2003 layout. -->
<BTFCut version="1.0">
  <Material name="diffuse" width="32" height="32" channels="3" seed="7">
    <Albedo pattern="noise" scale="8" octaves="3" colorA="0.80 0.74 0.62" colorB="0.30 0.22 0.16"/>
    <HeightField pattern="noise" scale="8" octaves="2" amplitude="0.6" shadows="true"/>
    <Output layout="ubo2003" format="jpg"/>
  </Material>
</BTFCut>
