<?xml version="1.0" encoding="UTF-8"?>
<!-- The default Compressor configuration: compressor compress.xml IN.onionBTF OUT.codeBTF -->
<BTFCut version="1.0">
  <Compressor>
    <OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>
    <OpenCL/>
    <Compute backend="opencl" minWork="262144"/>
    <Pipeline src="pipelines/hfm10.xml"/>
    <Stages src="stages/default.xml"/>
    <WindowManager>
      <Window size="11" sigma="1.5"/>
    </WindowManager>
    <CodeBTF>
      <Target>BTFCUT_ARG2</Target>
      <!-- refine="all": after the greedy pass, least-squares leaf rows and scales for the tokens as
           they are (compress/leaf_refinement.h; docs/compressor.md, "Refinement"): same size,
           lower error; "leaves" or "off" to compare. -->
      <Options optimizeCodebooks="true" floatBits="8" hdrLuminanceBits="16" refine="all"/>
    </CodeBTF>
  </Compressor>
</BTFCut>
