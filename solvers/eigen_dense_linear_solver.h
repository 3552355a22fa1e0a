#pragma once
// EigenDenseLinearSolver: a SUNLinearSolver (SUNDIALS' generic direct linear
// solver interface) that factors CVODE's dense Newton matrix M = I - gamma J
// with Eigen's partial-pivoting LU (Eigen::PartialPivLU) instead of
// SUNDIALS' own SUNLinSol_Dense (SUNDlsMat_denseGETRF / GETRS).
//
// Why: on the WBRV mission (60 states) SUNLinSol_Dense's factorisation and
// triangular solves were the largest cost of the run (docs/performance.md,
// Linear algebra): its column loops go through a double** per column and are
// not vectorised. Eigen's LU on the same column-major storage (a Map of the
// SUNDenseMatrix data, no copy of the matrix besides the LU's own) does the
// same arithmetic (Gaussian elimination with row partial pivoting: Golub &
// Van Loan, Matrix Computations, 4th ed., alg. 3.4.1), blocked and vectorised.
// The solution differs from SUNDIALS' only by rounding.
//
// Protocol (SUNDIALS 6.4 user guide, "The SUNLinearSolver API"):
//   setup(A): factor A; a singular factor (an exact zero pivot) returns
//     SUNLS_LUFACT_FAIL, a recoverable failure (CVODE retries with a smaller
//     step), as SUNLinSol_Dense does;
//   solve(A, x, b): x = A^-1 b with the last factorisation (b is read before
//     x is written, so x and b may be the same vector).
// Works with any SUNDenseMatrix (SUNMATRIX_DENSE) and serial N_Vector.

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace rlvsim {

/// A new solver for n x n systems (SUNLinSolFree destroys it); nullptr on failure.
SUNLinearSolver make_eigen_dense_linear_solver(sunindextype n, SUNContext context);

}  // namespace rlvsim
