<?xml version="1.0" encoding="UTF-8"?>
<!-- Preprocessor config for UTIA data sets: one folder per view (tv030_pv030/), files
     "tl000_pl000_tv030_pv030.png" (8-bit sRGB) or ".exr" (float, RGB or CIE XYZ).
     Usage: preprocessor preprocess_utia.xml IN_DIR OUT.tempBTF -->
<BTFCut version="1.0">
  <Preprocessor>
    <!-- layout:     ubo2003 | utia | atrium-hdr - file naming and image formats of the data set.
         dir:        the data set's top folder (BTFCUT_ARG1 = first argument after the config).
         name:       material name stored in the tempBTF header; empty = the folder's name.
         transfer:   how 8-bit images were encoded: gamma | srgb | linear. UTIA PNGs are sRGB.
                     Float (EXR) images are linear whatever this says.
         gamma:      exponent for transfer="gamma" only (linear = stored^gamma), 0.1..10.
         colorSpace: rgb | xyz - set xyz for EXR sets stored in CIE XYZ: they are converted to
                     linear Rec.709 RGB with the standard D65 matrix (needs f16 or f32 samples). -->
    <Input layout="utia" dir="BTFCUT_ARG1" name="" transfer="srgb" gamma="2.2" colorSpace="rgb"/>
    <!-- file:           the tempBTF to write (BTFCUT_ARG2); it appears only when complete.
         sampleType:     auto | u8 | f16 | f32. auto: PNG sets stay 8-bit (u8, sRGB recorded in the
                         header), EXR sets become f16; set f32 to keep full float precision.
         texelsPerBlock: texel records per checksummed block; 0 = blocks of about 4 MiB. -->
    <Output file="BTFCUT_ARG2" sampleType="auto" texelsPerBlock="0"/>
    <!-- memoryBudget:  the most memory the Preprocessor may hold ("512MiB", "2GiB", bytes); larger
                        sets are reshaped out of core through a band file in scratchDir.
         decodeThreads: threads decoding images (decoding dominates); 0 = one per hardware thread.
         scratchDir:    folder of the band file (deleted at once, as big as the output). -->
    <Reshaper memoryBudget="1GiB" decodeThreads="2" scratchDir="BTFCUT_TEMP_DIR"/>
  </Preprocessor>
</BTFCut>
