<?xml version="1.0" encoding="UTF-8"?>
<!-- previewer_int on a codeBTF decoded through the Evaluator: the sphere of scenes/sphere_env.xml
     under its directional light (L: the procedural sky; I: 4D / 6D, the Evaluator's kAngular4D /
     kFull6D). Usage:
       previewer_int previewer_int_codebtf.xml IN.codeBTF [--frames N --screenshot FILE.png]
     backend: auto (OpenCL when a device works, else C++) | opencl | cpu. -->
<BTFCut version="1.0">
  <PreviewerInteractive>
    <Sampler type="codeBTF" file="BTFCUT_ARG1" interpolation="4d" backend="auto" fadeAboveDeg="auto"/>
    <Scene src="../scenes/sphere_env.xml"/>
    <View lighting="directional" interpolation="4D" exposure="0" threads="2" orbitDegPerFrame="0"/>
  </PreviewerInteractive>
</BTFCut>
