<?xml version="1.0" encoding="UTF-8"?>
<!-- Original vs compressed (thesis 7.1, 8.4, Appendix B). Usage:
       previewer compare.xml ORIGINAL.{tempBTF|onionBTF} COMPRESSED.codeBTF OUT_DIR [--report r.json]
     renders the standard scene (scenes/compare_plane.xml, scenes/compare_sphere.xml: a tilted plane
     under a directional light, a sphere under a directional light and under a sky) from both and
     writes OUT_DIR/original.png, compressed.png, difference.png (|a - b| x 4 of the PNG values) and
     the linear EXRs, and logs MSSIM (luminance) and PSNR of the PNGs. The original's sampler follows
     its kind: tempBTF (Shepard k = 3 between measured directions) or onionBTF (multilinear grid). -->
<BTFCut version="1.0">
  <Previewer>
    <!-- interpolation: nearest | 4d | 6d, for the codeBTF (Evaluator) and the original alike;
         backend: auto (OpenCL when a device works, else C++) | opencl | cpu;
         --platform / --device pick the OpenCL device. -->
    <Compare original="BTFCUT_ARG1" compressed="BTFCUT_ARG2" outDir="BTFCUT_ARG3" interpolation="4d" backend="auto"
             exposure="0" differenceScale="4" columns="0">
      <Scene src="../scenes/compare_plane.xml"/>
      <Scene src="../scenes/compare_sphere.xml"/>
    </Compare>
    <!-- Large batches: each one is one Evaluate call (one kernel launch on OpenCL). -->
    <Render threads="2" batch="65536"/>
  </Previewer>
</BTFCut>
