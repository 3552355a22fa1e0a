// Validates EigenDenseLinearSolver, the SUNLinearSolver behind BDF's Newton
// systems (solvers/eigen_dense_linear_solver.h).
//
// Truth:
//   - a system A x = b built from a chosen x (b = A x, A = L U with known
//     well-conditioned factors, plus a row swap so that pivoting is needed):
//     the solve must return x to rounding (condition number below 1e3, so
//     1e-12 relative is a few hundred ulps);
//   - a singular matrix (two equal rows) must be reported as SUNLS_LUFACT_FAIL,
//     the recoverable failure SUNLinSol_Dense gives, not a NaN solution;
//   - through CVODE: a stiff linear system y' = A y with A = Q diag(-1, -100,
//     -1e4) Q^T (Q a rotation), whose solution is y(t) = Q exp(diag t) Q^T y0.
//     Both linear solvers must follow it within the global-error bound of the
//     other CVODE tests (100 local tolerances), in the same number of steps to
//     within a few (the Newton iterates differ by rounding only).

#include <doctest/doctest.h>

#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Dense>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "solvers/cvode_integrator.h"
#include "solvers/sundials_handles.h"
#include "solvers/eigen_dense_linear_solver.h"
#include "solvers/integrator.h"
#include "tests/solvers/test_systems.h"

namespace rlvsim {
namespace {

TEST_CASE("the Eigen LU solver returns the chosen solution of a pivoted system") {
  const SunContextHandle context = make_sun_context();  // solvers/sundials_handles.h
  constexpr int n = 6;
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n, n), U = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    U(i, i) = 2.0 + i;
    for (int j = i + 1; j < n; ++j) U(i, j) = 0.1 * (j - i);
    for (int j = 0; j < i; ++j) L(i, j) = 0.05 * (i + j);
  }
  Eigen::MatrixXd A = L * U;
  A.row(0).swap(A.row(3));  // pivoting is needed
  Eigen::VectorXd x_true(n);
  x_true << 1.0, -2.0, 0.5, 3.0, -0.25, 4.0;
  const Eigen::VectorXd b_true = A * x_true;

  SUNMatrix m = SUNDenseMatrix(n, n, context.get());
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(m), n, n) = A;  // column-major, as SUNDIALS stores it
  N_Vector x = N_VNew_Serial(n, context.get()), b = N_VNew_Serial(n, context.get());
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(b), n) = b_true;
  SUNLinearSolver ls = make_eigen_dense_linear_solver(n, context.get());
  REQUIRE(ls != nullptr);
  CHECK(SUNLinSolGetType(ls) == SUNLINEARSOLVER_DIRECT);
  CHECK(SUNLinSolInitialize(ls) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSetup(ls, m) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSolve(ls, m, x, b, 0.0) == SUNLS_SUCCESS);
  const Eigen::Map<const Eigen::VectorXd> x_got(N_VGetArrayPointer(x), n);
  CHECK((x_got - x_true).norm() < 1e-12 * x_true.norm());
  // x and b may be the same vector.
  REQUIRE(SUNLinSolSolve(ls, m, b, b, 0.0) == SUNLS_SUCCESS);
  CHECK((Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), n) - x_true).norm() < 1e-12 * x_true.norm());

  // Singular: two equal rows.
  A.row(2) = A.row(4);
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(m), n, n) = A;
  CHECK(SUNLinSolSetup(ls, m) == SUNLS_LUFACT_FAIL);
  CHECK(SUNLinSolLastFlag(ls) > 0);

  SUNLinSolFree(ls);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNMatDestroy(m);
}

TEST_CASE("BDF with either linear solver follows a stiff linear system to its closed-form solution") {
  // Q: rotation by 0.3 rad about (1, 2, 2)/3 (Rodrigues), eigenvalues -1, -100, -1e4.
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 2.0).normalized()).toRotationMatrix();
  const Eigen::Vector3d lambda(-1.0, -100.0, -1e4);
  const Eigen::Matrix3d A = Q * lambda.asDiagonal() * Q.transpose();
  const Eigen::Vector3d y0(1.0, -0.5, 2.0);
  auto exact = [&](double t) {
    const Eigen::Vector3d e(std::exp(lambda[0] * t), std::exp(lambda[1] * t), std::exp(lambda[2] * t));
    return Eigen::Vector3d(Q * e.asDiagonal() * Q.transpose() * y0);
  };
  long steps[2] = {0, 0};
  const LinearSolverKind kinds[2] = {LinearSolverKind::kEigenLu, LinearSolverKind::kSundialsDense};
  for (int k = 0; k < 2; ++k) {
    CAPTURE(to_string(kinds[k]));
    IntegratorSettings settings;
    settings.kind = IntegratorKind::kBdf;
    settings.rtol = 1e-8;
    settings.output_interval = 0.5;
    settings.linear_solver = kinds[k];
    test::LambdaSystem system;
    system.n = 3;
    system.atol = {1e-12, 1e-12, 1e-12};
    system.f = [&](double, std::span<const double> y, std::span<double> ydot) {
      Eigen::Map<Eigen::Vector3d>(ydot.data()) = A * Eigen::Map<const Eigen::Vector3d>(y.data());
      return RhsStatus::kOk;
    };
    test::Recorder sink;
    std::vector<double> y(y0.data(), y0.data() + 3);
    const RunResult r = CvodeIntegrator(settings).integrate(system, 0.0, y, 5.0, sink);
    REQUIRE(r.success);
    for (const auto& row : sink.rows) {
      CAPTURE(row.t);
      const Eigen::Vector3d e = exact(row.t);
      for (int i = 0; i < 3; ++i) CHECK(std::abs(row.y[i] - e[i]) < 100.0 * (settings.rtol * std::abs(e[i]) + 1e-12));
    }
    steps[k] = r.stats.steps;
  }
  INFO("steps: eigen_lu " << steps[0] << ", sundials_dense " << steps[1]);
  CHECK(std::abs(steps[0] - steps[1]) <= 3);
}

TEST_CASE("linear solver words parse and print both ways") {
  CHECK(parse_linear_solver_kind("eigen_lu") == LinearSolverKind::kEigenLu);
  CHECK(parse_linear_solver_kind("sundials_dense") == LinearSolverKind::kSundialsDense);
  CHECK(to_string(LinearSolverKind::kSundialsDense) == "sundials_dense");
  CHECK_THROWS_AS(parse_linear_solver_kind("klu"), std::invalid_argument);
}

}  // namespace
}  // namespace rlvsim
