<?xml version="1.0" encoding="UTF-8"?>
<!-- Default stages: 5 % of the texels in Halton order fill the codebooks with representative
     entries, the rest follow in sequence, still adding entries where nothing is similar enough.
     The comparison-order cache (6.3.6.1) is on for every compare node: with the block units it
     measured faster, smaller and slightly better than off (docs/compressor.md). -->
<Stages>
  <Stage name="seed" texels="5%" order="halton">
    <Node id="P4" orderCache="true"/>
    <Node id="P3" orderCache="true"/>
    <Node id="M" orderCache="true"/>
    <Node id="P2" orderCache="true"/>
    <Node id="P1" orderCache="true"/>
    <Node id="I2" orderCache="true"/>
    <Node id="I1" orderCache="true"/>
  </Stage>
  <Stage name="rest" texels="rest" order="sequential">
    <Node id="P4" orderCache="true"/>
    <Node id="P3" orderCache="true"/>
    <Node id="M" orderCache="true"/>
    <Node id="P2" orderCache="true"/>
    <Node id="P1" orderCache="true"/>
    <Node id="I2" orderCache="true"/>
    <Node id="I1" orderCache="true"/>
  </Stage>
</Stages>
