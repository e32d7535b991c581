<?xml version="1.0" encoding="UTF-8"?>
<!-- The validation pipeline of the thesis' Fig. 7.1 (HFM10's codebooks without the separate C
     codebook, 4.7): P4 splits thetaV, P3 phiV, M merges luminance and chrominance, P2/I2 split
     alpha, P1/I1 store beta rows. Scaling on P4, P3, M and P1 (4.4.5); chrominance unscaled. -->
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
  <Node id="P3" type="FindOrSplit" compare="ssimScaling" child="M" threshold="0.97"/>
  <Node id="M" type="FindOrPass" compare="ssimScaling" child="YCC" threshold="0.97"/>
  <!-- auto: YCbCr for LDR materials, LogLuv for HDR ones (3.5) -->
  <Node id="YCC" type="Transform" transform="auto" child="LC"/>
  <Node id="LC" type="SplitChannels">
    <Output channels="1" target="P2"/>
    <Output channels="2" target="I2"/>
  </Node>
  <!-- The leaves stricter than the levels above (0.99 against 0.97): every candidate an upper
       level compares against is rebuilt from leaf rows, so rough leaves make P4, P3 and M match
       less and the file grows. Measured at 64 x 64 against the uniform 0.97 (docs/accuracy-vs-time.md,
       "Strict leaves"): the default weave 442 KB -> 83 KB at 39.0 -> 40.1 dB rendered, stone_rough
       406 -> 324 KB at 39.8 -> 39.4 dB (+0.2 dB at equal bytes), lacquer_glossy +0.2 dB at equal
       bytes. HDR inputs (LogLuv leaves) keep 0.97 (hdrThreshold): on slate_hdr, decoded with the
       linear-RGB blend of LogLuv, 0.99 leaves cost 29-54 % more bytes for the same or a lower
       rendered PSNR (0.97 above: 1:103, 22.43 dB against 1:143, 22.42 dB; docs/accuracy-vs-time.md,
       "HDR after the LogLuv fix"). With the levels above comparing square roots, leaves at 0.9
       render slate_hdr better still (25.18 dB at 1:137 against 24.95 dB at 1:118) but double the
       linear error of the HDR hard cases (grazing: relative RMSE 0.13 -> 0.22): not the default. -->
  <Node id="P2" type="FindOrSplit" compare="ssim" child="P1" threshold="0.99" hdrThreshold="0.97"/>
  <Node id="P1" type="FindOrSave" compare="ssimScaling" threshold="0.99" hdrThreshold="0.97"/>
  <Node id="I2" type="FindOrSplit" compare="ssim" child="I1" threshold="0.99" hdrThreshold="0.97"/>
  <Node id="I1" type="FindOrSave" compare="ssim" threshold="0.99" hdrThreshold="0.97"/>
</Pipeline>
