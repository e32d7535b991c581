<?xml version="1.0" encoding="UTF-8"?>
<!-- Fig. 8.2 (d): luminance/chrominance separation in 4D, with the three stages of 7.1 (8.2):
     compressor compress_split4d.xml IN.onionBTF OUT.codeBTF -->
<BTFCut version="1.0">
  <Compressor>
    <OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>
    <OpenCL/>
    <Compute backend="opencl" minWork="262144"/>
    <Pipeline src="pipelines/split4d.xml"/>
    <Stages src="stages/split.xml"/>
    <WindowManager>
      <Window size="11" sigma="1.5"/>
    </WindowManager>
    <CodeBTF>
      <Target>BTFCUT_ARG2</Target>
      <Options optimizeCodebooks="true"/>
    </CodeBTF>
  </Compressor>
</BTFCut>
