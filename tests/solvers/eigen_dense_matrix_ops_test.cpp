// Validates the vectorised dense-matrix operations CVODE's linear setup uses
// (solvers/eigen_dense_matrix_ops.h).
//
// Truth: SUNDIALS' own SUNMatCopy_Dense and SUNMatScaleAddI_Dense, bit for
// bit (the header promises the same element-wise arithmetic), on random
// matrices of several shapes and scale factors, including a clone (CVODE's
// savedJ is a clone of the Newton matrix and must carry the same operations).
// A matrix that is not dense is refused and left unchanged.

#include <doctest/doctest.h>

#include <cstring>
#include <random>

#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "solvers/sundials_handles.h"
#include "solvers/eigen_dense_matrix_ops.h"

namespace rlvsim {
namespace {

void fill_random(SUNMatrix a, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  const sunindextype n = SUNDenseMatrix_LData(a);
  for (sunindextype k = 0; k < n; ++k) SUNDenseMatrix_Data(a)[k] = u(rng);
}

bool same_bits(SUNMatrix a, SUNMatrix b) {
  return SUNDenseMatrix_LData(a) == SUNDenseMatrix_LData(b) &&
         std::memcmp(SUNDenseMatrix_Data(a), SUNDenseMatrix_Data(b),
                     sizeof(double) * static_cast<std::size_t>(SUNDenseMatrix_LData(a))) == 0;
}

}  // namespace

TEST_CASE("copy and scale-add-identity equal SUNDIALS' dense operations bit for bit, also on a clone") {
  const SunContextHandle context = make_sun_context();  // solvers/sundials_handles.h
  std::mt19937_64 rng(60);
  for (sunindextype n : {1, 3, 17, 60}) {
    SUNMatrix reference = SUNDenseMatrix(n, n, context.get());
    SUNMatrix fast = SUNDenseMatrix(n, n, context.get());
    REQUIRE(use_eigen_dense_matrix_ops(fast));
    SUNMatrix fast_clone = SUNMatClone(fast);
    REQUIRE(fast_clone != nullptr);
    CHECK((fast_clone->ops->scaleaddi == fast->ops->scaleaddi));
    CHECK((fast_clone->ops->copy == fast->ops->copy));
    CHECK((fast->ops->scaleaddi != reference->ops->scaleaddi));
    for (double c : {-0.37, -1e-6, 2.5, 0.0}) {
      fill_random(reference, rng);
      // fast_clone = reference with the new copy (the source's op is used: copy it from the fast matrix).
      REQUIRE(SUNMatCopy_Dense(reference, fast) == SUNMAT_SUCCESS);
      REQUIRE(SUNMatCopy(fast, fast_clone) == SUNMAT_SUCCESS);
      CHECK(same_bits(fast_clone, reference));
      REQUIRE(SUNMatScaleAddI_Dense(c, reference) == SUNMAT_SUCCESS);
      REQUIRE(SUNMatScaleAddI(c, fast_clone) == SUNMAT_SUCCESS);
      INFO("n = " << n << ", c = " << c);
      CHECK(same_bits(fast_clone, reference));
    }
    SUNMatrix wrong_shape = SUNDenseMatrix(n + 1, n, context.get());
    CHECK(SUNMatCopy(fast, wrong_shape) == SUNMAT_ILL_INPUT);
    SUNMatDestroy(wrong_shape);
    SUNMatDestroy(fast_clone);
    SUNMatDestroy(fast);
    SUNMatDestroy(reference);
  }
}

TEST_CASE("a matrix that is not dense is refused and keeps its operations") {
  const SunContextHandle context = make_sun_context();  // solvers/sundials_handles.h
  SUNMatrix band = SUNBandMatrix(5, 1, 1, context.get());
  const auto before = band->ops->scaleaddi;
  CHECK_FALSE(use_eigen_dense_matrix_ops(band));
  CHECK((band->ops->scaleaddi == before));
  SUNMatDestroy(band);
  CHECK_FALSE(use_eigen_dense_matrix_ops(nullptr));
}

}  // namespace rlvsim
