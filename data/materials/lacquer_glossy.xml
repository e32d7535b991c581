<!-- Non-periodic, glossy, without cast shadows, LDR (UTIA PNGs): a lacquered surface over a drifting
     noise albedo; shading normals from a gentle noise relief (no shadows, no parallax) and a sharp
     GGX lobe whose roughness varies per texel and drifts across the sample. -->
<BTFCut version="1.0">
  <Material name="lacquer_glossy" width="64" height="64" channels="3" seed="23">
    <Albedo pattern="noise" scale="3" octaves="5" colorA="0.70 0.32 0.12" colorB="0.06 0.12 0.34" drift="0.4"/>
    <HeightField pattern="noise" scale="6" octaves="3" amplitude="1.0" parallax="false" shadows="false"
                 normals="true"/>
    <Specular model="ggx" color="0.06" alpha="0.07" fresnel="true" roughnessVariation="0.8"
              roughnessScale="3" roughnessDrift="0.4"/>
    <Output layout="utia" format="png" intensity="1.2"/>
    <Views preset="ubo81"/>
    <Lights preset="ubo81"/>
  </Material>
</BTFCut>
