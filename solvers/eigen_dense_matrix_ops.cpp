#include "solvers/eigen_dense_matrix_ops.h"

#include <Eigen/Core>
#include <sunmatrix/sunmatrix_dense.h>

namespace rlvsim {
namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXd>;

MatrixMap map_of(SUNMatrix a) {
  return MatrixMap(SUNDenseMatrix_Data(a), static_cast<Eigen::Index>(SUNDenseMatrix_Rows(a)),
                   static_cast<Eigen::Index>(SUNDenseMatrix_Columns(a)));
}

bool same_shape(SUNMatrix a, SUNMatrix b) {
  return SUNMatGetID(a) == SUNMATRIX_DENSE && SUNMatGetID(b) == SUNMATRIX_DENSE &&
         SUNDenseMatrix_Rows(a) == SUNDenseMatrix_Rows(b) && SUNDenseMatrix_Columns(a) == SUNDenseMatrix_Columns(b);
}

/// B = A (SUNMatCopy(A, B)).
int copy(SUNMatrix a, SUNMatrix b) {
  if (!same_shape(a, b)) return SUNMAT_ILL_INPUT;
  map_of(b) = map_of(a);
  return SUNMAT_SUCCESS;
}

/// A = c A + I (SUNMatScaleAddI).
int scale_add_identity(realtype c, SUNMatrix a) {
  MatrixMap m = map_of(a);
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}

SUNMatrix clone(SUNMatrix a) {
  SUNMatrix b = SUNMatClone_Dense(a);
  if (b != nullptr) use_eigen_dense_matrix_ops(b);
  return b;
}

}  // namespace

bool use_eigen_dense_matrix_ops(SUNMatrix a) {
  if (a == nullptr || SUNMatGetID(a) != SUNMATRIX_DENSE) return false;
  a->ops->copy = copy;
  a->ops->scaleaddi = scale_add_identity;
  a->ops->clone = clone;
  return true;
}

}  // namespace rlvsim
