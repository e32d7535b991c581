<?xml version="1.0" encoding="UTF-8"?>
<!-- Compare two images: MSSIM on luminance (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5,
     K1 = 0.01, K2 = 0.03), PSNR and RMSE over all channels, with dynamic range L (1 for PNG/LDR
     values in [0, 1]; for HDR EXR state the range you compare over). Values are compared as stored
     (PNG: sRGB-encoded, EXR: linear). Also writes |a - b| x 4 (Appendix B).
     Usage: previewer previewer_quality.xml REFERENCE TEST DIFFERENCE.png  [--report q.json] -->
<BTFCut version="1.0">
  <Previewer>
    <Quality reference="BTFCUT_ARG1" test="BTFCUT_ARG2" dynamicRange="1" difference="BTFCUT_ARG3" differenceScale="4"/>
  </Previewer>
</BTFCut>
