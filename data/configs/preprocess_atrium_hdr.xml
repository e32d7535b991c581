<?xml version="1.0" encoding="UTF-8"?>
<!-- Preprocessor config for Bonn ATRIUM HDR data sets: UBO2003 naming
     ("00008 tl000 pl000 tv030 pv030.hdr") with Radiance HDR images, stored as linear half floats.
     Usage: preprocessor preprocess_atrium_hdr.xml IN_DIR OUT.tempBTF -->
<BTFCut version="1.0">
  <Preprocessor>
    <!-- layout:     ubo2003 | utia | atrium-hdr - file naming and image formats of the data set.
         dir:        the data set's top folder (BTFCUT_ARG1 = first argument after the config).
         name:       material name stored in the tempBTF header; empty = the folder's name.
         transfer:   transfer of 8-bit images; Radiance HDR images are linear, so it is unused.
         colorSpace: rgb | xyz - xyz converts CIE XYZ images to linear Rec.709 RGB (D65). -->
    <Input layout="atrium-hdr" dir="BTFCUT_ARG1" name="" transfer="linear" colorSpace="rgb"/>
    <!-- file:           the tempBTF to write (BTFCUT_ARG2); it appears only when complete. The
                         header records the dynamic range as HDR.
         sampleType:     auto | f16 | f32 (u8 cannot hold HDR values). auto = f16: 11 significant
                         bits, more than RGBE's 8-bit mantissas; f32 doubles the file.
         texelsPerBlock: texel records per checksummed block; 0 = blocks of about 4 MiB. -->
    <Output file="BTFCUT_ARG2" sampleType="f16" texelsPerBlock="0"/>
    <!-- memoryBudget:  the most memory the Preprocessor may hold ("512MiB", "2GiB", bytes); larger
                        sets are reshaped out of core through a band file in scratchDir.
         decodeThreads: threads decoding images (decoding dominates); 0 = one per hardware thread.
         scratchDir:    folder of the band file (deleted at once, as big as the output). -->
    <Reshaper memoryBudget="1GiB" decodeThreads="2" scratchDir="BTFCUT_TEMP_DIR"/>
  </Preprocessor>
</BTFCut>
