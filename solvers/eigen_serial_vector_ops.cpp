#include "solvers/eigen_serial_vector_ops.h"

// Compiled with -ffp-contract=off (CMakeLists.txt): a * x + y must stay a
// multiplication and an addition, as in SUNDIALS' loops.

#include <cmath>

#include <Eigen/Core>
#include <nvector/nvector_serial.h>

namespace rlvsim {
namespace {

using ArrayMap = Eigen::Map<Eigen::ArrayXd>;

sunindextype length_of(N_Vector v) { return NV_LENGTH_S(v); }
double* data_of(N_Vector v) { return NV_DATA_S(v); }

/// v's elements as an Eigen array of n elements. SUNDIALS' loops run over
/// the length of the first input (x), so every operand is mapped with it.
ArrayMap map_of(N_Vector v, sunindextype n) { return ArrayMap(data_of(v), static_cast<Eigen::Index>(n)); }

/// sqrt with SUNDIALS' SUNRsqrt guard (0 for arguments <= 0).
double guarded_sqrt(double x) { return x <= 0.0 ? 0.0 : std::sqrt(x); }

// ---- elementwise operations --------------------------------------------------

/// y = y + a x, with SUNDIALS' a = 1 and a = -1 forms (Vaxpy_Serial).
void axpy(double a, N_Vector x, N_Vector y) {
  const sunindextype n = length_of(x);
  ArrayMap xs = map_of(x, n);
  ArrayMap ys = map_of(y, n);
  if (a == 1.0) {
    ys += xs;
  } else if (a == -1.0) {
    ys -= xs;
  } else {
    ys += a * xs;
  }
}

/// z = a x + b y (N_VLinearSum), through the same case analysis as
/// N_VLinearSum_Serial, so that each element is computed by the same
/// operations: which form is taken depends on a, b and aliasing only.
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  if (b == 1.0 && z == y) {  // y += a x
    axpy(a, x, y);
    return;
  }
  if (a == 1.0 && z == x) {  // x += b y
    axpy(b, y, x);
    return;
  }
  const sunindextype n = length_of(x);
  ArrayMap xs = map_of(x, n);
  ArrayMap ys = map_of(y, n);
  ArrayMap zs = map_of(z, n);
  if (a == 1.0 && b == 1.0) {
    zs = xs + ys;
  } else if (a == 1.0 && b == -1.0) {
    zs = xs - ys;
  } else if (a == -1.0 && b == 1.0) {
    zs = ys - xs;
  } else if (a == 1.0) {  // b is neither 1 nor -1
    zs = b * ys + xs;
  } else if (b == 1.0) {
    zs = a * xs + ys;
  } else if (a == -1.0) {
    zs = b * ys - xs;
  } else if (b == -1.0) {
    zs = a * xs - ys;
  } else if (a == b) {
    zs = a * (xs + ys);
  } else if (a == -b) {
    zs = a * (xs - ys);
  } else {
    zs = a * xs + b * ys;
  }
}

/// z = c (N_VConst); the length is z's, as in SUNDIALS.
void constant(double c, N_Vector z) { map_of(z, length_of(z)).setConstant(c); }

/// z = x y elementwise (N_VProd).
void product(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = length_of(x);
  map_of(z, n) = map_of(x, n) * map_of(y, n);
}

/// z = x / y elementwise (N_VDiv).
void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = length_of(x);
  map_of(z, n) = map_of(x, n) / map_of(y, n);
}

/// z = c x (N_VScale), with N_VScale_Serial's forms: in place x *= c, a copy
/// for c = 1, a negation for c = -1.
void scale(double c, N_Vector x, N_Vector z) {
  const sunindextype n = length_of(x);
  ArrayMap xs = map_of(x, n);
  if (z == x) {
    xs *= c;
    return;
  }
  ArrayMap zs = map_of(z, n);
  if (c == 1.0) {
    zs = xs;
  } else if (c == -1.0) {
    // A loop, not Eigen's -xs: Eigen 3.4's AVX pnegate is 0 - x, which gives
    // +0 for x = +0 where SUNDIALS' -x gives -0 (found by the test built with
    // -march=native). The compiler vectorises this with a sign-bit flip.
    const double* xd = data_of(x);
    double* zd = data_of(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    zs = c * xs;
  }
}

/// z = |x| elementwise (N_VAbs).
void absolute(N_Vector x, N_Vector z) {
  const sunindextype n = length_of(x);
  map_of(z, n) = map_of(x, n).abs();
}

/// z = 1 / x elementwise (N_VInv), written as the division SUNDIALS does.
void inverse(N_Vector x, N_Vector z) {
  const sunindextype n = length_of(x);
  map_of(z, n) = 1.0 / map_of(x, n);
}

/// z = x + b elementwise (N_VAddConst).
void add_constant(N_Vector x, double b, N_Vector z) {
  const sunindextype n = length_of(x);
  map_of(z, n) = map_of(x, n) + b;
}

// ---- reductions: plain loops in SUNDIALS' order (element 0 first) ------------

double dot_product(N_Vector x, N_Vector y) {
  const sunindextype n = length_of(x);
  const double* xd = data_of(x);
  const double* yd = data_of(y);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

double max_norm(N_Vector x) {
  const sunindextype n = length_of(x);
  const double* xd = data_of(x);
  double max = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    if (std::fabs(xd[i]) > max) max = std::fabs(xd[i]);
  }
  return max;
}

/// sum of (x_i w_i)^2 (N_VWSqrSumLocal).
double weighted_square_sum(N_Vector x, N_Vector w) {
  const sunindextype n = length_of(x);
  const double* xd = data_of(x);
  const double* wd = data_of(w);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

/// sum of (x_i w_i)^2 over the elements with id_i > 0 (N_VWSqrSumMaskLocal).
double weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const sunindextype n = length_of(x);
  const double* xd = data_of(x);
  const double* wd = data_of(w);
  const double* idd = data_of(id);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}

double wrms_norm(N_Vector x, N_Vector w) {
  return guarded_sqrt(weighted_square_sum(x, w) / static_cast<double>(length_of(x)));
}

double wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return guarded_sqrt(weighted_square_sum_mask(x, w, id) / static_cast<double>(length_of(x)));
}

double minimum(N_Vector x) {
  const sunindextype n = length_of(x);
  const double* xd = data_of(x);
  if (n <= 0) return 0.0;  // SUNDIALS reads x[0] regardless; an empty vector has none
  double min = xd[0];
  for (sunindextype i = 1; i < n; ++i) {
    if (xd[i] < min) min = xd[i];
  }
  return min;
}

double weighted_l2_norm(N_Vector x, N_Vector w) { return guarded_sqrt(weighted_square_sum(x, w)); }

double l1_norm(N_Vector x) {
  const sunindextype n = length_of(x);
  const double* xd = data_of(x);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) sum += std::fabs(xd[i]);
  return sum;
}

// ---- fused operations: SUNDIALS' generic fallbacks over the ops above ---------

/// z = sum c_i X_i as SUNDIALS' N_VLinearCombination does for a vector without
/// the fused operation: z = c_0 X_0 (scale), then z = z + c_i X_i (linear sum
/// with z == y, an axpy) for i = 1, ..., nvec - 1. X_0 == z and X_i == z are
/// handled as there (each pass sees the z of the passes before).
int linear_combination(int nvec, sunrealtype* c, N_Vector* xs, N_Vector z) {
  scale(c[0], xs[0], z);
  for (int i = 1; i < nvec; ++i) linear_sum(c[i], xs[i], 1.0, z, z);
  return 0;
}

/// Z_i = a_i x + Y_i, i = 0, ..., nvec - 1, as SUNDIALS' N_VScaleAddMulti does
/// for a vector without the fused operation: one linear sum per i, in order.
int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
  for (int i = 0; i < nvec; ++i) linear_sum(a[i], x, 1.0, ys[i], zs[i]);
  return 0;
}

}  // namespace

bool use_eigen_serial_vector_ops(N_Vector v) {
  if (v == nullptr || v->ops == nullptr || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL) return false;
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvmin = minimum;
  ops->nvwl2norm = weighted_l2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvdotprodlocal = dot_product;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvl1normlocal = l1_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_mask;
  // Only where SUNDIALS would run its generic fallback (the fused operations
  // are off by default for serial vectors): SUNDIALS' own fused operations,
  // if enabled, compute some cases differently (N_VLinearCombination_Serial
  // with two vectors is one linear sum, a x + b y, not a x, then + b y).
  if (ops->nvlinearcombination == nullptr) ops->nvlinearcombination = linear_combination;
  if (ops->nvscaleaddmulti == nullptr) ops->nvscaleaddmulti = scale_add_multi;
  return true;
}

}  // namespace rlvsim
