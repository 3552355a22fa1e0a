#pragma once
// Vectorised matrix operations for a SUNDenseMatrix: the copy and the
// "scale and add identity" that CVODE's linear solver interface (cvLsSetup)
// applies to the Newton matrix at every linear setup,
//   M = savedJ (SUNMatCopy),   M = I - gamma M (SUNMatScaleAddI with c = -gamma),
// done with Eigen on the same column-major storage instead of SUNDIALS'
// element loops through a double* per column.
//
// Why: on the WBRV mission (60 states, thousands of setups) the two were a
// tenth of the run's work (docs/performance.md, Newton-matrix operations),
// through element loops that do not vectorise. The arithmetic is the same element by element (c a_ij, then
// + 1 on the diagonal; a copy is a copy), so results are bit for bit those
// of SUNDIALS' ops.
//
// use_eigen_dense_matrix_ops(A) replaces the copy, scaleaddi and clone
// operations of A (a SUNMATRIX_DENSE); clone gives the copy (CVODE's savedJ)
// the same operations. Other operations stay SUNDIALS'.

#include <sundials/sundials_matrix.h>

namespace rlvsim {

/// Installs the operations above on a dense matrix; false (and nothing
/// changed) if A is not a SUNMATRIX_DENSE.
bool use_eigen_dense_matrix_ops(SUNMatrix a);

}  // namespace rlvsim
