#include "solvers/eigen_dense_linear_solver.h"


#include <Eigen/Core>
#include <Eigen/LU>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "solvers/direct_linear_solver.h"

namespace rlvsim {
namespace {

struct Content {
  explicit Content(sunindextype n) : lu(static_cast<Eigen::Index>(n)), rhs(static_cast<Eigen::Index>(n)) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd rhs;          ///< copy of b, so that x and b may alias
  sunindextype last_flag = 0;
};

Content* content_of(SUNLinearSolver s) { return static_cast<Content*>(s->content); }

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content* c = content_of(s);
  if (SUNMatGetID(a) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(a) != c->lu.rows() ||
      SUNDenseMatrix_Columns(a) != c->lu.rows()) {
    c->last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const Eigen::Map<const Eigen::MatrixXd> m(SUNDenseMatrix_Data(a), c->lu.rows(), c->lu.rows());
  c->lu.compute(m);
  // An exact zero pivot: the factor is singular (SUNLinSol_Dense reports the same).
  const auto diagonal = c->lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < diagonal.size(); ++i) {
    if (diagonal[i] == 0.0) {
      c->last_flag = i + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  c->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content* c = content_of(s);
  const Eigen::Index n = c->lu.rows();
  c->rhs = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), n);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(x), n) = c->lu.solve(c->rhs);
  c->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int space(SUNLinearSolver s, long* real_words, long* integer_words) {
  const long n = static_cast<long>(content_of(s)->lu.rows());
  *real_words = n * n + n;
  *integer_words = n;
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_eigen_dense_linear_solver(sunindextype n, SUNContext context) {
  if (n <= 0) return nullptr;
  return direct_linear_solver::make<Content>(context, setup, solve, space, n);
}

}  // namespace rlvsim
