<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case: a missing direction. One image (view 3, light 5) is absent from the measured set;
     the Preprocessor must refuse the set, naming the view folder and the light (docs/hard-cases.md). -->
<BTFCut version="1.0">
  <Material name="missing_image" width="4" height="4" channels="3" seed="17">
    <Albedo pattern="noise" scale="2" colorA="0.6 0.4 0.2" colorB="0.2 0.3 0.5"/>
    <Output layout="utia" format="exr"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="30" count="4"/><Ring elevation="60" count="6"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="30" count="4" azimuthOffset="45"/><Ring elevation="60" count="6" azimuthOffset="30"/></Lights>
    <Defects><Missing view="3" light="5"/></Defects>
  </Material>
</BTFCut>
