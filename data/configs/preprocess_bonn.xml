<?xml version="1.0" encoding="UTF-8"?>
<!-- Preprocessor config for Bonn BTF database files (UBO2014 and later): one binary .btf file in
     btflib's DFMF ("!DFMF08FCR"), FMF ("!FMF12FCER", "!FMF06FCR", "!FMF06FC"), PVF ("!PVF06FCR",
     "!PVF06FC") or BDI ("!BDIF06R2!") format; the format is found from the file's signature.
     Usage: preprocessor preprocess_bonn.xml IN.btf OUT.tempBTF
     The measured directions (UBO2014: 151 views x 151 lights) are carried into the tempBTF as they
     are; the Resampler interpolates from any such table. -->
<BTFCut version="1.0">
  <Preprocessor>
    <!-- layout:       bonn - a single Bonn .btf file instead of a folder of images.
         file:         the .btf file (BTFCUT_ARG1 = first argument after the config).
         name:         material name stored in the tempBTF header; empty = the file's stem.
         logEpsilon:   the epsilon of the log colour models (9-12) and of dynamicRange="log",
                       which the files do not store; btflib's default is 1e-5.
         dynamicRange: linear | log - log when the data set was stored as log(x + logEpsilon)
                       (btflib's "dynamic range reduction"; known from the measurement, not the file).
         The colour model, half floats and the cosine flag (samples divided by the light's cos theta)
         are read from the file itself. -->
    <Input layout="bonn" file="BTFCUT_ARG1" name="" logEpsilon="1e-5" dynamicRange="linear"/>
    <!-- The texel window to keep (x to the right, y down, from the file's first texel): UBO2014
         files are 400x400 texels or more; remove the element to keep every texel.
    <Crop x="0" y="0" width="64" height="64"/> -->
    <!-- file:           the tempBTF to write (BTFCUT_ARG2); it appears only when complete.
         sampleType:     auto | f16 | f32 (auto = f16). Values beyond 65504 need f32 (an error
                         names the first one otherwise).
         texelsPerBlock: texel records per checksummed block; 0 = blocks of about 4 MiB. -->
    <Output file="BTFCUT_ARG2" sampleType="auto" texelsPerBlock="0"/>
    <!-- memoryBudget:  the most memory the Preprocessor may hold: the DFMF factors of the window
                        plus a chunk of decoded texels (151x151 RGB: 267 KiB per texel as floats).
         decodeThreads: threads multiplying the DFMF factors; 0 = one per hardware thread. -->
    <Reshaper memoryBudget="1GiB" decodeThreads="2"/>
  </Preprocessor>
</BTFCut>
