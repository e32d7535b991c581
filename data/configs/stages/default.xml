<?xml version="1.0" encoding="UTF-8"?>
<!-- Default stages: 5 % of the texels in Halton order fill the codebooks with representative
     entries, the rest follow in sequence, still adding entries where nothing is similar enough. -->
<Stages>
  <Stage name="seed" texels="5%" order="halton"/>
  <Stage name="rest" texels="rest" order="sequential"/>
</Stages>
