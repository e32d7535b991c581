// One query's Gaussian-RBF system (Gram matrix of its k nearest samples, regularized Cholesky,
// fallbacks), compiled as OpenCL C 1.2 by the resampler kernels and as C++ by btf::resample.
//
// Contract (docs/formats.md, "Which directions the Resampler samples", and rbf_solver.h):
//   - Weights w with value(query) = sum_i w_i f(center_i); they depend on geometry only.
//   - A query closer than BTF_RBF_EXACT_DISTANCE to a center gets weight 1 on that center.
//   - G + lambda I is factored with lambda = lambda0, then x1000 per retry (BTF_RBF_ATTEMPTS tries)
//     while a pivot is below BTF_RBF_PIVOT_FLOOR or a weight is not finite.
//   - normalize: the weights are divided by their sum, so constants are reproduced exactly. With
//     or without it, a sum below BTF_RBF_MIN_SUM (epsilon far too large: the query sees no
//     center) falls back.
//   - Fallback: normalized Gaussian weights exp(-(eps r)^2) / sum, or weight 1 on the nearest
//     center where even those underflow. No path returns NaN or Inf for finite input.
// Include guards, not #pragma once: the OpenCL source loader inlines this file into the kernel text.
#ifndef BTF_RESAMPLER_RBF_SYSTEM_H
#define BTF_RESAMPLER_RBF_SYSTEM_H

#ifdef __OPENCL_C_VERSION__
#ifndef BTF_RBF_REAL
#error "the kernel prelude defines BTF_RBF_REAL (double where the device has fp64, else float)"
#endif
#define BTF_RBF_FUNCTION static inline
#define BTF_RBF_BEGIN
#define BTF_RBF_END
#define BTF_RBF_FINITE(x) isfinite(x)
#else
#include <cmath>
#define BTF_RBF_REAL double
#define BTF_RBF_FUNCTION inline
#define BTF_RBF_BEGIN     \
  namespace btf::shared { \
  using std::exp;         \
  using std::sqrt;
#define BTF_RBF_END }
#define BTF_RBF_FINITE(x) std::isfinite(x)
#endif

/* Largest k a system may have (private arrays of the kernel are sized by it). */
#ifndef BTF_RBF_MAX_K
#define BTF_RBF_MAX_K 32
#endif
/* Dimension of the sample space: view unit vector and light unit vector, each weighted. */
#define BTF_RBF_DIM 6
#define BTF_RBF_ATTEMPTS 5
/* Feature-space distances are chord lengths of unit vectors (<= 2 per part): 1e-9 is far below any
   measurement spacing and far above rounding of the unit vectors. */
#define BTF_RBF_EXACT_DISTANCE ((BTF_RBF_REAL)1e-9)
/* The Gram matrix has a unit diagonal, so a pivot is at most 1: below 1e-8 the solve would
   amplify rounding (1e-16) of the right-hand side by more than 1e8, e.g. split the weight of
   near-twin samples at random. Such systems are retried with more regularization instead.
   Float kernels (no fp64) set a floor scaled to float's epsilon in their prelude. */
#ifndef BTF_RBF_PIVOT_FLOOR
#define BTF_RBF_PIVOT_FLOOR ((BTF_RBF_REAL)1e-8)
#endif
#define BTF_RBF_MIN_SUM ((BTF_RBF_REAL)1e-6)

/* Status of one system; the host counts them per kind and logs the counts once. */
#define BTF_RBF_SOLVED 0
#define BTF_RBF_EXACT 1
#define BTF_RBF_REGULARIZED 2
#define BTF_RBF_FALLBACK 3

BTF_RBF_BEGIN

BTF_RBF_FUNCTION BTF_RBF_REAL BtfRbfDistance(const BTF_RBF_REAL* a, const BTF_RBF_REAL* b) {
  BTF_RBF_REAL sum = 0;
  for (int d = 0; d < BTF_RBF_DIM; ++d) {
    const BTF_RBF_REAL diff = a[d] - b[d];
    sum += diff * diff;
  }
  return sqrt(sum);
}

/* Cholesky of gram + lambda I into `factor` (lower, row-major k x k); 0 when a pivot is too small. */
BTF_RBF_FUNCTION int BtfRbfCholesky(const BTF_RBF_REAL* gram, int k, BTF_RBF_REAL lambda, BTF_RBF_REAL* factor) {
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j <= i; ++j) {
      BTF_RBF_REAL sum = gram[i * k + j] + (i == j ? lambda : (BTF_RBF_REAL)0);
      for (int m = 0; m < j; ++m) sum -= factor[i * k + m] * factor[j * k + m];
      if (i == j) {
        /* the negated test also rejects NaN */
        if (!(sum > BTF_RBF_PIVOT_FLOOR)) return 0;
        factor[i * k + i] = sqrt(sum);
      } else {
        factor[i * k + j] = sum / factor[j * k + j];
      }
    }
  }
  return 1;
}

/* Weights of one query. centers: k x BTF_RBF_DIM (nearest first), query: BTF_RBF_DIM.
   epsilon: the shape parameter, or with `adaptive` a multiplier of 1 / (mean center distance).
   scratch: 2 k^2 reals. weights: k reals out. Returns a BTF_RBF_* status. */
BTF_RBF_FUNCTION int BtfRbfWeights(const BTF_RBF_REAL* centers, const BTF_RBF_REAL* query, int k, BTF_RBF_REAL epsilon,
                                   int adaptive, BTF_RBF_REAL lambda0, int normalize, BTF_RBF_REAL* scratch,
                                   BTF_RBF_REAL* weights) {
  BTF_RBF_REAL* gram = scratch;
  BTF_RBF_REAL* factor = scratch + k * k;
  int nearest = 0;
  BTF_RBF_REAL nearestDistance = (BTF_RBF_REAL)0;
  BTF_RBF_REAL meanDistance = (BTF_RBF_REAL)0;
  for (int i = 0; i < k; ++i) {
    const BTF_RBF_REAL r = BtfRbfDistance(centers + i * BTF_RBF_DIM, query);
    weights[i] = r; /* distances for now */
    meanDistance += r;
    /* Ties (symmetric measurement grids have many) go to the lower index, also where the kernel's
       and the host's roundings of equal distances differ: one answer on every device. */
    if (i == 0 || r < nearestDistance * ((BTF_RBF_REAL)1 - (BTF_RBF_REAL)1e-6)) {
      nearestDistance = r;
      nearest = i;
    }
  }
  meanDistance /= (BTF_RBF_REAL)k;
  if (nearestDistance <= BTF_RBF_EXACT_DISTANCE) {
    for (int i = 0; i < k; ++i) weights[i] = (BTF_RBF_REAL)(i == nearest ? 1 : 0);
    return BTF_RBF_EXACT;
  }
  /* meanDistance >= nearestDistance > 0 here, so the adaptive shape is finite. */
  const BTF_RBF_REAL eps = adaptive ? epsilon / meanDistance : epsilon;
  const BTF_RBF_REAL eps2 = eps * eps;
  for (int i = 0; i < k; ++i) {
    gram[i * k + i] = (BTF_RBF_REAL)1;
    for (int j = 0; j < i; ++j) {
      const BTF_RBF_REAL r = BtfRbfDistance(centers + i * BTF_RBF_DIM, centers + j * BTF_RBF_DIM);
      const BTF_RBF_REAL g = exp(-eps2 * r * r);
      gram[i * k + j] = g;
      gram[j * k + i] = g;
    }
  }
  /* Right-hand side phi(|q - x_i|); kept in `rhs` (the upper triangle of `factor` is never used
     by the factorization, but a separate array is clearer and k <= BTF_RBF_MAX_K). */
  BTF_RBF_REAL rhs[BTF_RBF_MAX_K];
  for (int i = 0; i < k; ++i) rhs[i] = exp(-eps2 * weights[i] * weights[i]);

  BTF_RBF_REAL lambda = lambda0;
  for (int attempt = 0; attempt < BTF_RBF_ATTEMPTS; ++attempt) {
    if (BtfRbfCholesky(gram, k, lambda, factor)) {
      /* forward then backward substitution: L y = rhs, L^T w = y */
      for (int i = 0; i < k; ++i) {
        BTF_RBF_REAL sum = rhs[i];
        for (int m = 0; m < i; ++m) sum -= factor[i * k + m] * weights[m];
        weights[i] = sum / factor[i * k + i];
      }
      for (int i = k - 1; i >= 0; --i) {
        BTF_RBF_REAL sum = weights[i];
        for (int m = i + 1; m < k; ++m) sum -= factor[m * k + i] * weights[m];
        weights[i] = sum / factor[i * k + i];
      }
      BTF_RBF_REAL total = 0;
      int finite = 1;
      for (int i = 0; i < k; ++i) {
        finite = finite && BTF_RBF_FINITE(weights[i]);
        total += weights[i];
      }
      /* A sum near 0 means the query sees none of its centers (epsilon far too large): the plain
         interpolant would be 0 there, which is no estimate of anything. */
      if (finite && total > BTF_RBF_MIN_SUM) {
        if (normalize) {
          for (int i = 0; i < k; ++i) weights[i] /= total;
        }
        return attempt == 0 ? BTF_RBF_SOLVED : BTF_RBF_REGULARIZED;
      }
      if (finite) break; /* solvable but the query sees no center: more lambda will not help */
    }
    lambda = (lambda > (BTF_RBF_REAL)1e-12 ? lambda : (BTF_RBF_REAL)1e-12) * (BTF_RBF_REAL)1000;
  }
  /* Fallback: normalized Gaussian weights, or the nearest center where they underflow. */
  BTF_RBF_REAL total = 0;
  for (int i = 0; i < k; ++i) {
    weights[i] = rhs[i];
    total += rhs[i];
  }
  if (total > (BTF_RBF_REAL)1e-30 && BTF_RBF_FINITE(total)) {
    for (int i = 0; i < k; ++i) weights[i] /= total;
  } else {
    for (int i = 0; i < k; ++i) weights[i] = (BTF_RBF_REAL)(i == nearest ? 1 : 0);
  }
  return BTF_RBF_FALLBACK;
}

BTF_RBF_END

#endif /* BTF_RESAMPLER_RBF_SYSTEM_H */
