<?xml version="1.0" encoding="UTF-8"?>
<!-- Preprocessor config for Bonn UBO2003 data sets: one folder per view (tv030_pv030/), JPEG files
     "00008 tl000 pl000 tv030 pv030.jpg". Usage: preprocessor preprocess_ubo2003.xml IN_DIR OUT.tempBTF -->
<BTFCut version="1.0">
  <Preprocessor>
    <!-- layout:     ubo2003 | utia | atrium-hdr - file naming and image formats of the data set.
         dir:        the data set's top folder (BTFCUT_ARG1 = first argument after the config).
         name:       material name stored in the tempBTF header; empty = the folder's name.
         transfer:   how 8-bit images were encoded: gamma | srgb | linear. UBO2003 JPEGs are
                     gamma-encoded; the samples are stored as they are and the transfer is recorded
                     in the header, so readers of the tempBTF get linear values back.
         gamma:      exponent for transfer="gamma" (linear = stored^gamma), 0.1..10.
         colorSpace: rgb | xyz - xyz converts CIE XYZ images to linear Rec.709 RGB (D65). -->
    <Input layout="ubo2003" dir="BTFCUT_ARG1" name="" transfer="gamma" gamma="2.2" colorSpace="rgb"/>
    <!-- file:           the tempBTF to write (BTFCUT_ARG2); it appears only when complete.
         sampleType:     auto | u8 | f16 | f32. auto keeps 8-bit images at 1 byte per sample
                         (u8 with the transfer above) and stores float images as f16; f16 / f32
                         store linear values (8-bit images are linearized first).
         texelsPerBlock: texel records per checksummed block; 0 = blocks of about 4 MiB. -->
    <Output file="BTFCUT_ARG2" sampleType="auto" texelsPerBlock="0"/>
    <!-- memoryBudget:  the most memory the Preprocessor may hold ("512MiB", "2GiB", bytes). When the
                        whole set fits, it is transposed in memory; otherwise the rows of every
                        image go to horizontal bands of a scratch file that are transposed one at a
                        time (81x81 images of 256x256 RGB: 1.3 GB of samples, 2 bands at 1GiB).
         decodeThreads: threads decoding images (decoding dominates); 0 = one per hardware thread.
         scratchDir:    folder of the band file (deleted at once, as big as the output). -->
    <Reshaper memoryBudget="1GiB" decodeThreads="2" scratchDir="BTFCUT_TEMP_DIR"/>
  </Preprocessor>
</BTFCut>
