# Independent MSSIM for the Previewer's quality test: scikit-image's structural_similarity with the
# parameters of Wang et al. 2004 (Gaussian 11x11, sigma 1.5, K1 0.01, K2 0.03, population variances).
# Usage: python mssim_reference.py WIDTH HEIGHT L A.f64 B.f64  -> prints the MSSIM
import sys

import numpy as np
from skimage.metrics import structural_similarity

width, height, dynamic_range = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
a = np.fromfile(sys.argv[4], dtype="<f8").reshape(height, width)
b = np.fromfile(sys.argv[5], dtype="<f8").reshape(height, width)
value = structural_similarity(a, b, data_range=dynamic_range, gaussian_weights=True, sigma=1.5,
                              use_sample_covariance=False, K1=0.01, K2=0.03)
print(f"{value:.12f}")
