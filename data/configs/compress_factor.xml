<?xml version="1.0" encoding="UTF-8"?>
<!-- The factor codec (issue 11; docs/compressor.md, "The factor codec"):
       compressor compress_factor.xml IN.onionBTF OUT.codeBTF
     The material as a transform-coded factorization instead of MLVQ codebooks: per channel of YCbCr
     (LDR) or of YCbCr of square roots (HDR) the mean and the leading components, both factors on one
     quantization step, deflated. `step` is the only rate knob (smaller: larger file, lower error; on
     the 64 x 64 stone 1.6 gives 39 KB, 0.4 94 KB, 0.1 220 KB). The Evaluator decodes it in C++ and on
     OpenCL; its 4D queries are slower than MLVQ's (docs/accuracy-vs-time.md). -->
<BTFCut version="1.0">
  <Compressor>
    <OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>
    <Factor step="0.1" maxComponents="64" domain="auto"/>
    <CodeBTF><Target>BTFCUT_ARG2</Target></CodeBTF>
  </Compressor>
</BTFCut>
