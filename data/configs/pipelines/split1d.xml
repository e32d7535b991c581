<?xml version="1.0" encoding="UTF-8"?>
<!-- The 1D luminance/chrominance split (thesis Fig. 8.2 (a)): luminance and chrominance are
     compressed separately from the level on which blocks have 1 angular dimension left (only
     the beta rows are stored per component). Above the split the nodes compare RGB with the
     scaling modifier; below it the luminance nodes scale, the chrominance nodes do not (4.4.5). -->
<Pipeline root="P4">
  <!-- Block units (SSIM over the block's own angular samples) by default; the thesis' window
       units (the candidate replaces the centre texel of the Gaussian window) stay available as
       windowSsim / windowSsimScaling. Why and the measured trade-off: docs/compressor.md,
       "Choosing the compare unit and thresholds". prune: bound-based candidate pruning (exact); index: the candidate index
       (compress/candidate_index.h; index="false" = exhaustive search, used to measure it). -->
  <CompareUnit id="ssim" type="BlockSSIM" k1="0.01" k2="0.03" range="auto" prune="true" index="true"/>
  <CompareUnit id="ssimScaling" type="BlockSSIMScaling" k1="0.01" k2="0.03" range="auto" prune="true" index="true"/>
  <CompareUnit id="windowSsim" type="SSIM" k1="0.01" k2="0.03" range="auto"/>
  <CompareUnit id="windowSsimScaling" type="SSIMScaling" k1="0.01" k2="0.03" range="auto"/>
  <Node id="P4" type="FindOrSplit" compare="ssimScaling" child="P3" threshold="0.97"/>
  <Node id="P3" type="FindOrSplit" compare="ssimScaling" child="P2" threshold="0.97"/>
  <Node id="P2" type="FindOrSplit" compare="ssimScaling" child="M" threshold="0.97"/>
  <Node id="M" type="FindOrPass" compare="ssimScaling" child="YCC" threshold="0.97"/>
  <!-- auto: YCbCr for LDR materials, LogLuv for HDR ones (3.5) -->
  <Node id="YCC" type="Transform" transform="auto" child="LC"/>
  <Node id="LC" type="SplitChannels">
    <Output channels="1" target="P1L"/>
    <Output channels="2" target="P1C"/>
  </Node>
  <Node id="P1L" type="FindOrSave" compare="ssimScaling" threshold="0.97"/>
  <Node id="P1C" type="FindOrSave" compare="ssim" threshold="0.97"/>
</Pipeline>
