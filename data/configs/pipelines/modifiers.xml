<?xml version="1.0" encoding="UTF-8"?>
<!-- The validation pipeline (hfm10.xml) with the rotating and mirroring modifiers of
     docs/compressor.md, "Modifiers": P4 (the whole texel) searches every view-azimuth rotation of
     every entry, plain and mirrored (y -> -y); P3 and M, whose blocks still hold alpha, search
     every entry plain and mirrored across the view's plane. Rotation needs the view azimuth in
     the block (only above the first FindOrSplit), mirror needs alpha (not on beta rows). -->
<Pipeline root="P4">
  <CompareUnit id="ssim" type="BlockSSIM" k1="0.01" k2="0.03" range="auto" prune="true" index="true"/>
  <CompareUnit id="ssimScaling" type="BlockSSIMScaling" k1="0.01" k2="0.03" range="auto" prune="true" index="true"/>
  <CompareUnit id="windowSsim" type="SSIM" k1="0.01" k2="0.03" range="auto"/>
  <CompareUnit id="windowSsimScaling" type="SSIMScaling" k1="0.01" k2="0.03" range="auto"/>
  <Node id="P4" type="FindOrSplit" compare="ssimScaling" child="P3" threshold="0.97" rotate="true" mirror="true"/>
  <Node id="P3" type="FindOrSplit" compare="ssimScaling" child="M" threshold="0.97" mirror="true"/>
  <Node id="M" type="FindOrPass" compare="ssimScaling" child="YCC" threshold="0.97" mirror="true"/>
  <!-- auto: YCbCr for LDR materials, LogLuv for HDR ones (3.5) -->
  <Node id="YCC" type="Transform" transform="auto" child="LC"/>
  <Node id="LC" type="SplitChannels">
    <Output channels="1" target="P2"/>
    <Output channels="2" target="I2"/>
  </Node>
  <Node id="P2" type="FindOrSplit" compare="ssim" child="P1" threshold="0.97"/>
  <Node id="P1" type="FindOrSave" compare="ssimScaling" threshold="0.97"/>
  <Node id="I2" type="FindOrSplit" compare="ssim" child="I1" threshold="0.97"/>
  <Node id="I1" type="FindOrSave" compare="ssim" threshold="0.97"/>
</Pipeline>
