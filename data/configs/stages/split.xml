<?xml version="1.0" encoding="UTF-8"?>
<!-- The three stages of 7.1 for the Fig. 8.2 pipelines: 1.25 % of the texels with every threshold
     at 0.99 in Halton order, 4 % relaxed in Halton order, then the rest in sequence with every
     codebook locked. -->
<Stages>
  <Stage name="strict" texels="1.25%" order="halton" threshold="0.99"/>
  <Stage name="relaxed" texels="4%" order="halton"/>
  <Stage name="locked" texels="rest" order="sequential" lock="true"/>
</Stages>
