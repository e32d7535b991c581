<?xml version="1.0" encoding="UTF-8"?>
<!-- The default configuration with the rotating and mirroring modifiers on the top nodes
     (pipelines/modifiers.xml; measured in docs/compressor.md, "Modifiers"):
     compressor compress_modifiers.xml IN.onionBTF OUT.codeBTF -->
<BTFCut version="1.0">
  <Compressor>
    <OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>
    <OpenCL/>
    <Compute backend="opencl" minWork="262144"/>
    <Pipeline src="pipelines/modifiers.xml"/>
    <Stages src="stages/default.xml"/>
    <WindowManager>
      <Window size="11" sigma="1.5"/>
    </WindowManager>
    <CodeBTF>
      <Target>BTFCUT_ARG2</Target>
      <Options optimizeCodebooks="true" floatBits="8" hdrLuminanceBits="16"/>
    </CodeBTF>
  </Compressor>
</BTFCut>
