// Validates the faster serial N_Vector operations (solvers/eigen_serial_vector_ops.h).
//
// Truth: SUNDIALS' own operations, bit for bit (the header promises the same
// floating-point operations in the same order). Every replaced operation is
// called through SUNDIALS' generic N_V* functions on two vectors with the same
// random contents: one with SUNDIALS' ops (the reference) and one cloned from
// a vector with the replaced ops (so clones are checked to carry them). The
// coefficients of the linear sums and scales take every branch of
// N_VLinearSum_Serial / N_VScale_Serial (1, -1, a == b, a == -b, 0, other);
// the aliasing cases z == x, z == y, z == x == y, X[0] == z and X[i] == z are
// run on both vectors. Then CVODE itself (BDF, dense linear solver, a stiff
// linear system) is run twice, with and without the replaced ops, and every
// step, every interpolated output and the counters must be identical.
//
// Lengths 1, 3, 17 and 60: 60 is the WBRV mission's state; the odd lengths
// leave a remainder after Eigen's two-element (SSE2) or four-element (AVX)
// packets.

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "solvers/eigen_serial_vector_ops.h"
#include "solvers/sundials_handles.h"
#include "tests/same_bits.h"

namespace rlvsim {
namespace {

constexpr sunindextype kLengths[] = {1, 3, 17, 60};

using test::same_bits;

bool same_bits(N_Vector a, N_Vector b) {
  return NV_LENGTH_S(a) == NV_LENGTH_S(b) &&
         std::memcmp(NV_DATA_S(a), NV_DATA_S(b), sizeof(double) * static_cast<std::size_t>(NV_LENGTH_S(a))) == 0;
}

/// Random contents in [-1e3, 1e3] (a spread of magnitudes and signs), with
/// an exact zero at a random place (the 0 / x, 1 / 0 and mask cases).
void fill_random(N_Vector v, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  const sunindextype n = NV_LENGTH_S(v);
  for (sunindextype i = 0; i < n; ++i) NV_DATA_S(v)[i] = u(rng);
  if (n > 2) NV_DATA_S(v)[std::uniform_int_distribution<sunindextype>(0, n - 1)(rng)] = 0.0;
}

void copy_contents(N_Vector from, N_Vector to) {
  std::memcpy(NV_DATA_S(to), NV_DATA_S(from), sizeof(double) * static_cast<std::size_t>(NV_LENGTH_S(from)));
}

/// A vector with SUNDIALS' ops and one cloned from a vector with the
/// replaced ops, both with the same random contents.
struct VectorPair {
  N_Vector reference = nullptr;
  N_Vector fast = nullptr;

  VectorPair(N_Vector fast_template, SUNContext context, std::mt19937_64& rng)
      : reference(N_VNew_Serial(NV_LENGTH_S(fast_template), context)), fast(N_VClone(fast_template)) {
    fill_random(reference, rng);
    copy_contents(reference, fast);
  }
  ~VectorPair() {
    N_VDestroy(fast);
    N_VDestroy(reference);
  }
  VectorPair(const VectorPair&) = delete;
  VectorPair& operator=(const VectorPair&) = delete;

  void refill(std::mt19937_64& rng) {
    fill_random(reference, rng);
    copy_contents(reference, fast);
  }
  bool same() const { return same_bits(reference, fast); }
};

/// Applies op to the reference vectors, then to the fast ones (op is given
/// which member of each VectorPair to use), and tells whether out then
/// holds the same bits in both.
template <class Op>
bool same_after(const VectorPair& out, Op op) {
  op(&VectorPair::reference);
  op(&VectorPair::fast);
  return out.same();
}

// Coefficients that take every branch of N_VLinearSum_Serial and N_VScale_Serial.
constexpr double kCoefficients[] = {1.0, -1.0, 0.0, 0.37, -0.37, 2.5, -1e-6};

}  // namespace

TEST_CASE("clones of a vector with the replaced ops carry them; SUNDIALS' vectors are unchanged") {
  const SunContextHandle context = make_sun_context();  // solvers/sundials_handles.h
  N_Vector plain = N_VNew_Serial(5, context.get());
  N_Vector fast = N_VNew_Serial(5, context.get());
  REQUIRE(use_eigen_serial_vector_ops(fast));
  CHECK((fast->ops->nvlinearsum != plain->ops->nvlinearsum));
  CHECK((fast->ops->nvwrmsnorm != plain->ops->nvwrmsnorm));
  CHECK((plain->ops->nvlinearsum == N_VLinearSum_Serial));
  CHECK((plain->ops->nvlinearcombination == nullptr));  // SUNDIALS' default: fused ops off
  CHECK((fast->ops->nvlinearcombination != nullptr));
  N_Vector clone = N_VClone(fast);
  N_Vector empty_clone = N_VCloneEmpty(fast);
  N_Vector* array = N_VCloneVectorArray(2, fast);
  for (N_Vector v : {clone, empty_clone, array[0], array[1]}) {
    CHECK((v->ops->nvlinearsum == fast->ops->nvlinearsum));
    CHECK((v->ops->nvscale == fast->ops->nvscale));
    CHECK((v->ops->nvlinearcombination == fast->ops->nvlinearcombination));
    CHECK((v->ops->nvscaleaddmulti == fast->ops->nvscaleaddmulti));
    CHECK((v->ops->nvwrmsnorm == fast->ops->nvwrmsnorm));
    CHECK((v->ops->nvwsqrsumlocal == fast->ops->nvwsqrsumlocal));
  }
  N_VDestroyVectorArray(array, 2);
  N_VDestroy(empty_clone);
  N_VDestroy(clone);
  N_VDestroy(fast);
  N_VDestroy(plain);
}

TEST_CASE("linear sum and scale equal SUNDIALS' bit for bit in every branch and aliasing case") {
  const SunContextHandle context = make_sun_context();
  std::mt19937_64 rng(60);
  for (sunindextype n : kLengths) {
    N_Vector fast_template = N_VNew_Serial(n, context.get());
    REQUIRE(use_eigen_serial_vector_ops(fast_template));
    VectorPair x(fast_template, context.get(), rng);
    VectorPair y(fast_template, context.get(), rng);
    VectorPair z(fast_template, context.get(), rng);
    for (double a : kCoefficients) {
      for (double b : kCoefficients) {
        INFO("n = " << n << ", a = " << a << ", b = " << b);
        // z = a x + b y, z distinct from x and y
        CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VLinearSum(a, x.*v, b, y.*v, z.*v); }));
        // z == y (SUNDIALS' axpy when b == 1)
        CHECK(same_after(y, [&](N_Vector VectorPair::*v) { N_VLinearSum(a, x.*v, b, y.*v, y.*v); }));
        // z == x (axpy when a == 1: CVODE's predictor, zn[j-1] += zn[j])
        CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VLinearSum(a, x.*v, b, y.*v, x.*v); }));
        // z == x == y
        CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VLinearSum(a, x.*v, b, x.*v, x.*v); }));
        x.refill(rng);
        y.refill(rng);
      }
      INFO("n = " << n << ", c = " << a);
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VScale(a, x.*v, z.*v); }));
      CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VScale(a, x.*v, x.*v); }));  // in place
      x.refill(rng);
    }
    N_VDestroy(fast_template);
  }
}

TEST_CASE("the other elementwise operations equal SUNDIALS' bit for bit, also in place") {
  const SunContextHandle context = make_sun_context();
  std::mt19937_64 rng(61);
  for (sunindextype n : kLengths) {
    INFO("n = " << n);
    N_Vector fast_template = N_VNew_Serial(n, context.get());
    REQUIRE(use_eigen_serial_vector_ops(fast_template));
    VectorPair x(fast_template, context.get(), rng);
    VectorPair y(fast_template, context.get(), rng);
    VectorPair z(fast_template, context.get(), rng);
    for (int repeat = 0; repeat < 3; ++repeat) {
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VConst(-0.37, z.*v); }));
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VProd(x.*v, y.*v, z.*v); }));
      // y may hold a zero: +-inf or NaN, the same.
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VDiv(x.*v, y.*v, z.*v); }));
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VAbs(x.*v, z.*v); }));
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VInv(x.*v, z.*v); }));
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VAddConst(x.*v, 1e-6, z.*v); }));
      // in place (z == x, z == y)
      CHECK(same_after(y, [&](N_Vector VectorPair::*v) { N_VProd(x.*v, y.*v, y.*v); }));
      CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VDiv(x.*v, y.*v, x.*v); }));
      CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VAbs(x.*v, x.*v); }));
      CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VInv(x.*v, x.*v); }));
      CHECK(same_after(x, [&](N_Vector VectorPair::*v) { N_VAddConst(x.*v, -2.5, x.*v); }));
      x.refill(rng);
      y.refill(rng);
    }
    N_VDestroy(fast_template);
  }
}

TEST_CASE("signed zeros, infinities, NaN and subnormals come out as in SUNDIALS' ops") {
  // Special values in x (y finite, except one infinity), so that every element
  // combines at most one NaN: which of two NaN payloads survives an addition
  // depends on the operand order in the machine code, which neither SUNDIALS
  // nor this code specifies.
  const SunContextHandle context = make_sun_context();
  std::mt19937_64 rng(64);
  constexpr sunindextype n = 17;
  N_Vector fast_template = N_VNew_Serial(n, context.get());
  REQUIRE(use_eigen_serial_vector_ops(fast_template));
  VectorPair x(fast_template, context.get(), rng);
  VectorPair y(fast_template, context.get(), rng);
  VectorPair z(fast_template, context.get(), rng);
  const double specials[] = {0.0, -0.0, std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::denorm_min(), -1e-310, 1.0, -1.0};
  for (std::size_t i = 0; i < std::size(specials); ++i) {
    NV_DATA_S(x.reference)[i] = NV_DATA_S(x.fast)[i] = specials[i];
    NV_DATA_S(y.reference)[i + 1] = NV_DATA_S(y.fast)[i + 1] = (i % 2 == 0) ? 0.0 : -0.0;
  }
  NV_DATA_S(y.reference)[n - 1] = NV_DATA_S(y.fast)[n - 1] = std::numeric_limits<double>::infinity();
  for (double a : kCoefficients) {
    for (double b : kCoefficients) {
      INFO("a = " << a << ", b = " << b);
      CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VLinearSum(a, x.*v, b, y.*v, z.*v); }));
    }
    INFO("c = " << a);
    CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VScale(a, x.*v, z.*v); }));
  }
  CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VProd(x.*v, y.*v, z.*v); }));
  CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VDiv(x.*v, y.*v, z.*v); }));
  CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VAbs(x.*v, z.*v); }));
  CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VInv(x.*v, z.*v); }));
  CHECK(same_after(z, [&](N_Vector VectorPair::*v) { N_VAddConst(x.*v, -0.0, z.*v); }));
  CHECK(same_bits(N_VMaxNorm(x.reference), N_VMaxNorm(x.fast)));  // the NaN is skipped by both
  CHECK(same_bits(N_VMin(x.reference), N_VMin(x.fast)));
  // The sum of squares meets two NaNs here (x's NaN, then inf * 0): which one
  // survives is the unspecified operand order again, so only NaN is required.
  CHECK(std::isnan(N_VWrmsNorm(x.reference, y.reference)));
  CHECK(std::isnan(N_VWrmsNorm(x.fast, y.fast)));
  N_VDestroy(fast_template);
}

TEST_CASE("the norms and reductions equal SUNDIALS' bit for bit") {
  const SunContextHandle context = make_sun_context();
  std::mt19937_64 rng(62);
  for (sunindextype n : kLengths) {
    INFO("n = " << n);
    N_Vector fast_template = N_VNew_Serial(n, context.get());
    REQUIRE(use_eigen_serial_vector_ops(fast_template));
    VectorPair x(fast_template, context.get(), rng);
    VectorPair w(fast_template, context.get(), rng);
    VectorPair id(fast_template, context.get(), rng);  // mask: about half the elements > 0
    for (int repeat = 0; repeat < 5; ++repeat) {
      CHECK(same_bits(N_VDotProd(x.reference, w.reference), N_VDotProd(x.fast, w.fast)));
      CHECK(same_bits(N_VMaxNorm(x.reference), N_VMaxNorm(x.fast)));
      CHECK(same_bits(N_VWrmsNorm(x.reference, w.reference), N_VWrmsNorm(x.fast, w.fast)));
      CHECK(same_bits(N_VWrmsNormMask(x.reference, w.reference, id.reference),
                      N_VWrmsNormMask(x.fast, w.fast, id.fast)));
      CHECK(same_bits(N_VMin(x.reference), N_VMin(x.fast)));
      CHECK(same_bits(N_VWL2Norm(x.reference, w.reference), N_VWL2Norm(x.fast, w.fast)));
      CHECK(same_bits(N_VL1Norm(x.reference), N_VL1Norm(x.fast)));
      CHECK(same_bits(N_VDotProdLocal(x.reference, w.reference), N_VDotProdLocal(x.fast, w.fast)));
      CHECK(same_bits(N_VMaxNormLocal(x.reference), N_VMaxNormLocal(x.fast)));
      CHECK(same_bits(N_VMinLocal(x.reference), N_VMinLocal(x.fast)));
      CHECK(same_bits(N_VL1NormLocal(x.reference), N_VL1NormLocal(x.fast)));
      CHECK(same_bits(N_VWSqrSumLocal(x.reference, w.reference), N_VWSqrSumLocal(x.fast, w.fast)));
      CHECK(same_bits(N_VWSqrSumMaskLocal(x.reference, w.reference, id.reference),
                      N_VWSqrSumMaskLocal(x.fast, w.fast, id.fast)));
      x.refill(rng);
      w.refill(rng);
      id.refill(rng);
    }
    N_VDestroy(fast_template);
  }
}

TEST_CASE("linear combination and scale-add-multi equal SUNDIALS' generic operations bit for bit") {
  // SUNDIALS' serial vectors have no fused operations by default; the generic
  // N_VLinearCombination and N_VScaleAddMulti then loop over scale and linear
  // sum. That is what the reference computes here, and what CVODE ran before.
  const SunContextHandle context = make_sun_context();
  std::mt19937_64 rng(63);
  constexpr int kMaxVectors = 6;  // CVODE: q + 1 <= 6 (BDF order 5)
  for (sunindextype n : kLengths) {
    N_Vector fast_template = N_VNew_Serial(n, context.get());
    REQUIRE(use_eigen_serial_vector_ops(fast_template));
    std::vector<std::unique_ptr<VectorPair>> xs;
    std::vector<std::unique_ptr<VectorPair>> ys;
    for (int i = 0; i < kMaxVectors; ++i) {
      xs.push_back(std::make_unique<VectorPair>(fast_template, context.get(), rng));
      ys.push_back(std::make_unique<VectorPair>(fast_template, context.get(), rng));
    }
    VectorPair z(fast_template, context.get(), rng);
    std::uniform_int_distribution<int> pick(0, static_cast<int>(std::size(kCoefficients)) - 1);
    for (int nvec = 1; nvec <= kMaxVectors; ++nvec) {
      for (int repeat = 0; repeat < 4; ++repeat) {
        INFO("n = " << n << ", nvec = " << nvec << ", repeat = " << repeat);
        std::vector<double> c(static_cast<std::size_t>(nvec));
        for (double& ci : c) ci = kCoefficients[pick(rng)];
        std::vector<N_Vector> x_reference;
        std::vector<N_Vector> x_fast;
        std::vector<N_Vector> y_reference;
        std::vector<N_Vector> y_fast;
        for (int i = 0; i < nvec; ++i) {
          x_reference.push_back(xs[static_cast<std::size_t>(i)]->reference);
          x_fast.push_back(xs[static_cast<std::size_t>(i)]->fast);
          y_reference.push_back(ys[static_cast<std::size_t>(i)]->reference);
          y_fast.push_back(ys[static_cast<std::size_t>(i)]->fast);
        }
        // z = sum c_i X_i (CVodeGetDky)
        REQUIRE(N_VLinearCombination(nvec, c.data(), x_reference.data(), z.reference) == 0);
        REQUIRE(N_VLinearCombination(nvec, c.data(), x_fast.data(), z.fast) == 0);
        CHECK(z.same());
        // X_0 == z, and (repeat 1, 3) X_last == z as well
        VectorPair& aliased = *xs[0];
        if (repeat % 2 == 1) {
          x_reference.back() = aliased.reference;
          x_fast.back() = aliased.fast;
        }
        REQUIRE(N_VLinearCombination(nvec, c.data(), x_reference.data(), aliased.reference) == 0);
        REQUIRE(N_VLinearCombination(nvec, c.data(), x_fast.data(), aliased.fast) == 0);
        CHECK(aliased.same());
        // Z_i = c_i x + Y_i with Z == Y (CVODE's Nordsieck updates), then Z != Y
        const VectorPair& x = *xs[1];
        REQUIRE(N_VScaleAddMulti(nvec, c.data(), x.reference, y_reference.data(), y_reference.data()) == 0);
        REQUIRE(N_VScaleAddMulti(nvec, c.data(), x.fast, y_fast.data(), y_fast.data()) == 0);
        for (int i = 0; i < nvec; ++i) CHECK(ys[static_cast<std::size_t>(i)]->same());
        std::vector<N_Vector> z_reference(static_cast<std::size_t>(nvec), z.reference);
        std::vector<N_Vector> z_fast(static_cast<std::size_t>(nvec), z.fast);
        z_reference[0] = xs[2]->reference;  // Z_0 another vector, the rest all z
        z_fast[0] = xs[2]->fast;
        REQUIRE(N_VScaleAddMulti(nvec, c.data(), x.reference, y_reference.data(), z_reference.data()) == 0);
        REQUIRE(N_VScaleAddMulti(nvec, c.data(), x.fast, y_fast.data(), z_fast.data()) == 0);
        CHECK(z.same());
        CHECK(xs[2]->same());
        for (const auto& v : xs) v->refill(rng);
        for (const auto& v : ys) v->refill(rng);
      }
    }
    N_VDestroy(fast_template);
  }
}

TEST_CASE("SUNDIALS' own fused operations, if enabled, are kept") {
  const SunContextHandle context = make_sun_context();
  N_Vector v = N_VNew_Serial(4, context.get());
  REQUIRE(N_VEnableFusedOps_Serial(v, SUNTRUE) == 0);
  REQUIRE(use_eigen_serial_vector_ops(v));
  CHECK((v->ops->nvlinearcombination == N_VLinearCombination_Serial));
  CHECK((v->ops->nvscaleaddmulti == N_VScaleAddMulti_Serial));
  CHECK((v->ops->nvlinearsum != N_VLinearSum_Serial));
  N_VDestroy(v);
}

TEST_CASE("a vector that is not serial is refused and keeps its operations") {
  const SunContextHandle context = make_sun_context();
  N_Vector custom = N_VNewEmpty(context.get());
  custom->ops->nvgetvectorid = [](N_Vector) { return SUNDIALS_NVEC_CUSTOM; };
  CHECK_FALSE(use_eigen_serial_vector_ops(custom));
  CHECK((custom->ops->nvlinearsum == nullptr));
  N_VFreeEmpty(custom);
  CHECK_FALSE(use_eigen_serial_vector_ops(nullptr));
}

namespace {

/// y' = A y, eigenvalues -1000 and -1 +- 2i: stiff, oscillating, closed form
/// not needed (the run is compared with itself).
int stiff_rhs(sunrealtype, N_Vector y, N_Vector ydot, void*) {
  const double* v = NV_DATA_S(y);
  double* d = NV_DATA_S(ydot);
  d[0] = -1000.0 * v[0] + 999.0 * v[1];
  d[1] = -v[1] + 2.0 * v[2];
  d[2] = -2.0 * v[1] - v[2];
  return 0;
}

/// Every step's t and y, interpolated y and y' between steps (CVodeGetDky,
/// k = 0 and 1) and the counters of one BDF run to t = 20 s.
std::vector<double> cvode_run(bool replaced_ops) {
  const SunContextHandle context = make_sun_context();
  N_Vector y = N_VNew_Serial(3, context.get());
  N_Vector dky = N_VNew_Serial(3, context.get());
  if (replaced_ops) {
    REQUIRE(use_eigen_serial_vector_ops(y));
    REQUIRE(use_eigen_serial_vector_ops(dky));
  }
  NV_DATA_S(y)[0] = 1.0;
  NV_DATA_S(y)[1] = 0.5;
  NV_DATA_S(y)[2] = -0.25;
  SUNMatrix a = SUNDenseMatrix(3, 3, context.get());
  SUNLinearSolver ls = SUNLinSol_Dense(y, a, context.get());
  void* mem = CVodeCreate(CV_BDF, context.get());
  REQUIRE(CVodeInit(mem, stiff_rhs, 0.0, y) == CV_SUCCESS);
  REQUIRE(CVodeSStolerances(mem, 1e-8, 1e-10) == CV_SUCCESS);
  REQUIRE(CVodeSetLinearSolver(mem, ls, a) == CV_SUCCESS);
  std::vector<double> record;
  double t = 0.0;
  double t_previous = 0.0;
  while (t < 20.0) {
    REQUIRE(CVode(mem, 20.0, y, &t, CV_ONE_STEP) >= 0);
    record.push_back(t);
    record.insert(record.end(), NV_DATA_S(y), NV_DATA_S(y) + 3);
    for (int k = 0; k <= 1; ++k) {
      REQUIRE(CVodeGetDky(mem, 0.5 * (t_previous + t), k, dky) == CV_SUCCESS);
      record.insert(record.end(), NV_DATA_S(dky), NV_DATA_S(dky) + 3);
    }
    t_previous = t;
  }
  long steps = 0;
  long rhs = 0;
  long setups = 0;
  CVodeGetNumSteps(mem, &steps);
  CVodeGetNumRhsEvals(mem, &rhs);
  CVodeGetNumLinSolvSetups(mem, &setups);
  record.push_back(static_cast<double>(steps));
  record.push_back(static_cast<double>(rhs));
  record.push_back(static_cast<double>(setups));
  CVodeFree(&mem);
  SUNLinSolFree(ls);
  SUNMatDestroy(a);
  N_VDestroy(dky);
  N_VDestroy(y);
  return record;
}

}  // namespace

TEST_CASE("a CVODE BDF run with the replaced ops is bit for bit the run with SUNDIALS' ops") {
  const std::vector<double> reference = cvode_run(false);
  const std::vector<double> fast = cvode_run(true);
  // 10 numbers a step and 3 counters; rtol 1e-8 over 20 time constants takes well over 100 steps
  REQUIRE(reference.size() > 100 * 10);
  REQUIRE(fast.size() == reference.size());
  CHECK(std::memcmp(fast.data(), reference.data(), sizeof(double) * reference.size()) == 0);
}

}  // namespace rlvsim
