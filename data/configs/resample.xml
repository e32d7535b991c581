<?xml version="1.0" encoding="UTF-8"?>
<!-- Resampler config, the default: Gaussian RBF on the CPU, k = 8, precomputed weights.
     Usage: resampler resample.xml IN.tempBTF OUT.onionBTF. Which directions are sampled and how
     the outside of the measurement is treated: docs/formats.md, "Which directions the Resampler samples". -->
<BTFCut version="1.0">
  <Resampler>
    <Input file="BTFCUT_ARG1"/>
    <!-- encoding:       f32 | f16 - linear values (HDR and multispectral data keep their meaning).
         texelsPerBlock: texel records per checksummed block; 0 = blocks of about 4 MiB. -->
    <Output file="BTFCUT_ARG2" encoding="f32" texelsPerBlock="0"/>
    <!-- Counts of (thetaV, phiV, alpha, beta), the thesis' (16, 7, 11, 11) = 13,552 values per channel.
         View azimuths k*360/n (0 included, 360 = 0 not repeated); view elevations evenly over
         [0, maxViewElevationDeg]; alpha, beta evenly over [-maxDeg, +maxDeg], end points included. -->
    <Discretization viewAzimuths="16" viewElevations="7" alphas="11" betas="11"
                    maxViewElevationDeg="90" maxAlphaDeg="90" maxBetaDeg="90"/>
    <!-- Grid points beyond the measurement: a view above the highest measured view elevation, a
         light above the highest measured light elevation. clamp (move down the meridian to the
         highest measured elevation) | zero (value 0) | extrapolate (use the nearest samples as they are). -->
    <Outside view="clamp" light="clamp"/>
    <!-- type:       nearest | rbf-cpu | rbf-opencl
         k:          measured samples per query, 1..32 (nearest: always 1)
         viewWeight, lightWeight: weights of the view and light unit vectors in the 6D sample space
         shape:      adaptive (eps = epsilon / mean distance to the k samples) | fixed (eps = epsilon)
         epsilon:    Gaussian shape phi(r) = exp(-(eps r)^2)
         regularization: added to the Gram diagonal; raised x1000 (up to 4 times) when Cholesky fails
         normalize:  weights sum to 1 (constants reproduced exactly)
         clampNegative: negative results (overshoot) become 0
         weights:    precomputed (each system solved once, reused for all texels) | per-texel (thesis) -->
    <Interpolator type="rbf-cpu" k="8" viewWeight="1" lightWeight="1" shape="adaptive" epsilon="1"
                  regularization="1e-10" normalize="true" clampNegative="true" weights="precomputed"/>
    <!-- budget: the most memory the batches, weights and geometry may use; threads: 0 = all cores. -->
    <Memory budget="512MiB" threads="2"/>
  </Resampler>
</BTFCut>
