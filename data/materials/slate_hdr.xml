<!-- Non-periodic, glossy with cast shadows, HDR (ATRIUM .hdr, about 1e-3 .. 1e3): an albedo mixed
     geometrically over two decades, a noise relief casting shadows, a sharp GGX lobe with per-texel
     roughness, and a brightness drift across the sample. -->
<BTFCut version="1.0">
  <Material name="slate_hdr" width="64" height="64" channels="3" seed="37">
    <Albedo pattern="noise" scale="4" octaves="4" mix="log" colorA="0.45 0.42 0.40" colorB="0.004 0.006 0.012"
            drift="0.35"/>
    <HeightField pattern="noise" scale="5" octaves="3" amplitude="1.2" parallax="true" shadows="true" normals="true"/>
    <Specular model="ggx" color="0.9" alpha="0.04" fresnel="true" roughnessVariation="0.5" roughnessScale="6"/>
    <Output layout="atrium" format="hdr" intensity="4"/>
    <Views preset="ubo81"/>
    <Lights preset="ubo81"/>
  </Material>
</BTFCut>
