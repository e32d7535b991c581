<?xml version="1.0" encoding="UTF-8"?>
<!-- Several materials into one codeBTF (thesis 3.6): compressor compress_materials.xml A.onionBTF
     B.onionBTF OUT.codeBTF. The materials need the same discretization, channel count and dynamic
     range; they are compressed one after another through the same pipeline and stages, sharing
     every codebook below the root (each gets its own Materials codebook). Add a <Material> line
     per further material; names must be unique (the Evaluator selects by name or index). -->
<BTFCut version="1.0">
  <Compressor>
    <Materials>
      <Material name="first" file="BTFCUT_ARG1"/>
      <Material name="second" file="BTFCUT_ARG2"/>
    </Materials>
    <OpenCL/>
    <Compute backend="opencl" minWork="262144"/>
    <Pipeline src="pipelines/hfm10.xml"/>
    <Stages src="stages/default.xml"/>
    <WindowManager>
      <Window size="11" sigma="1.5"/>
    </WindowManager>
    <CodeBTF>
      <Target>BTFCUT_ARG3</Target>
      <Options optimizeCodebooks="true" floatBits="8" hdrLuminanceBits="16"/>
    </CodeBTF>
  </Compressor>
</BTFCut>
