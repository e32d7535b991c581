<?xml version="1.0" encoding="UTF-8"?>
<!-- The three stages of the thesis' 7.1: 1.25 % of the texels with strict thresholds in Halton
     order, 4 % relaxed in Halton order, then the rest in sequence with every codebook locked. -->
<Stages>
  <Stage name="strict" texels="1.25%" order="halton">
    <Node id="P4" threshold="0.99"/>
    <Node id="P3" threshold="0.99"/>
    <Node id="M" threshold="0.99"/>
    <Node id="P2" threshold="0.99"/>
    <Node id="P1" threshold="0.99"/>
    <Node id="I2" threshold="0.99"/>
    <Node id="I1" threshold="0.99"/>
  </Stage>
  <Stage name="relaxed" texels="4%" order="halton"/>
  <Stage name="locked" texels="rest" order="sequential" lock="true"/>
</Stages>
