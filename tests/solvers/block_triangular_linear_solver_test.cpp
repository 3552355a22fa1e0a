// Validates BlockTriangularLinearSolver, the SUNLinearSolver that factors only
// the diagonal blocks of the Newton matrix's block triangular form
// (solvers/block_triangular_linear_solver.h).
//
// Truth:
//   - random 60 x 60 matrices with a planted block triangular structure (one
//     block of 30, as the mission's big block of 23-39 states, the rest 1..12;
//     each block irreducible by a cycle through it), hidden by a random
//     symmetric permutation: the solver must find exactly the planted blocks,
//     and its solution must be backward stable (the residual of LU with
//     partial pivoting, Higham, Accuracy and Stability of Numerical
//     Algorithms, 2nd ed., thm. 9.4) and agree with Eigen's FullPivLU and with
//     EigenDenseLinearSolver within the forward-error bound of the two
//     residuals;
//   - a dense matrix is one block (plain LU), a diagonal one n blocks whose
//     solve is one correctly rounded division each;
//   - a singular matrix is reported as SUNLS_LUFACT_FAIL with last_flag the
//     1-based original index of the first column whose pivot is exactly zero,
//     in the documented order (blocks in solve order, ascending states within
//     a block);
//   - through CVODE: a stiff block triangular linear system (a fast decay and
//     two damped oscillators, each driving a fourth state one way) with a
//     closed-form solution, followed within the global-error bound of the
//     other CVODE tests.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "solvers/block_triangular_linear_solver.h"
#include "solvers/eigen_dense_linear_solver.h"
#include "solvers/sundials_handles.h"
#include "tests/same_bits.h"

// Counts every operator new of this test program, so that a test can assert
// that setup and solve allocate nothing. All the plain, array and nothrow
// forms are replaced (a sanitizer runtime defines the ones left out, and its
// delete must never see this malloc, nor this free its new); the aligned
// forms are left alone, whole: nothing here is over-aligned.
namespace {
long g_allocations = 0;
void* counted_allocation(std::size_t size) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* counted_allocation_or_throw(std::size_t size) {
  if (void* p = counted_allocation(size)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t size) { return counted_allocation_or_throw(size); }
void* operator new[](std::size_t size) { return counted_allocation_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_allocation(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_allocation(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace rlvsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using MakeSolver = SUNLinearSolver (*)(sunindextype, SUNContext);

/// One linear solver with its own context, matrix and vectors (declared in the
/// order sundials_handles.h asks for: the context is destroyed last).
struct Fixture {
  explicit Fixture(int size, MakeSolver make = make_block_triangular_linear_solver)
      : n(size),
        context(make_sun_context()),
        matrix(make_dense_matrix(static_cast<std::size_t>(size), context.get())),
        x(make_serial_vector(static_cast<std::size_t>(size), context.get())),
        b(make_serial_vector(static_cast<std::size_t>(size), context.get())),
        solver(make(size, context.get())) {}

  /// Loads a into the dense matrix (column-major, as SUNDIALS stores it) and sets up.
  int setup(const Eigen::MatrixXd& a) {
    Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(matrix.get()), n, n) = a;
    return SUNLinSolSetup(solver.get(), matrix.get());
  }
  /// x = A^-1 rhs with the last setup's factors (REQUIREs success).
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) {
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(b.get()), n) = rhs;
    REQUIRE(SUNLinSolSolve(solver.get(), matrix.get(), x.get(), b.get(), 0.0) == SUNLS_SUCCESS);
    return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(x.get()), n);
  }
  BlockTriangularStats stats() const { return block_triangular_stats(solver.get()); }

  int n;
  SunContextHandle context;
  SunMatrixHandle matrix;
  NVectorHandle x, b;
  SunLinearSolverHandle solver;
};

// ---- Random matrices ---------------------------------------------------------

/// A nonzero value of random sign and magnitude in [0.1, 1] (never an exact
/// zero, which would change the pattern).
double nonzero_value(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> magnitude(0.1, 1.0);
  return (rng() % 2 == 0 ? 1.0 : -1.0) * magnitude(rng);
}

struct Planted {
  Eigen::MatrixXd a;
  int blocks = 0;
  int largest = 0;
};

/// A 60 x 60 block lower triangular matrix under a random symmetric
/// permutation. 60 states, one block of 30 and blocks of 1..12: the mission's
/// shape (a big block of 23-39 states, small blocks). Inside a block: a cycle
/// (irreducible: exactly one strongly connected component) and 20 % further
/// entries; below the blocks 10 % couplings: 415-470 nonzeros over the 20
/// seeds, the upper half of the mission's 300-500 of 3600. Each row's dominant
/// entry, 1 + the sum of the row's other magnitudes, makes the matrix a column
/// permutation of a strictly row diagonally dominant one with margin 1 (so
/// ||A^-1||_inf <= 1, Varah's bound: well conditioned, as I - gamma J is for
/// small gamma). It sits on the diagonal in even blocks (the Newton matrix's
/// shape) and on a random permutation of the block's columns in odd blocks, so
/// that partial pivoting must swap rows there (and some diagonals are zero).
Planted planted_matrix(std::uint64_t seed) {
  constexpr int n = 60;
  std::mt19937_64 rng(seed);
  std::vector<int> sizes{30};
  std::uniform_int_distribution<int> size_draw(1, 12);
  for (int total = 30; total < n;) {
    sizes.push_back(std::min(size_draw(rng), n - total));
    total += sizes.back();
  }
  std::shuffle(sizes.begin(), sizes.end(), rng);  // the big block anywhere in the order
  std::bernoulli_distribution in_block(0.2), coupling(0.1);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  int start = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const int s = sizes[k];
    std::vector<int> dominant(static_cast<std::size_t>(s));
    std::iota(dominant.begin(), dominant.end(), 0);
    if (k % 2 == 1) std::shuffle(dominant.begin(), dominant.end(), rng);
    for (int r = 0; r < s; ++r) {
      const int row = start + r;
      for (int col = 0; col < start; ++col) {
        if (coupling(rng)) m(row, col) = nonzero_value(rng);
      }
      for (int c = 0; c < s; ++c) {
        if (in_block(rng)) m(row, start + c) = nonzero_value(rng);
      }
      if (s > 1) m(row, start + (r + 1) % s) = nonzero_value(rng);  // the cycle r -> r + 1
      const int big = start + dominant[static_cast<std::size_t>(r)];
      m(row, big) = 0.0;
      m(row, big) = (rng() % 2 == 0 ? 1.0 : -1.0) * (1.0 + m.row(row).cwiseAbs().sum());
    }
    start += s;
  }
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Planted p;
  p.a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p.a(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(j)]) = m(i, j);
  }
  p.blocks = static_cast<int>(sizes.size());
  p.largest = *std::max_element(sizes.begin(), sizes.end());
  return p;
}

Eigen::VectorXd random_vector(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = value(rng);
  return v;
}

int nonzeros(const Eigen::MatrixXd& a) { return static_cast<int>((a.array() != 0.0).count()); }

// ---- Error measures ------------------------------------------------------------

/// A x - b accumulated in long double, so that the residual of a backward
/// stable double solve (of order eps ||A|| ||x||) is not lost in its own rounding.
std::vector<long double> residual(const Eigen::MatrixXd& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  std::vector<long double> r(static_cast<std::size_t>(a.rows()));
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    long double sum = -static_cast<long double>(b[i]);
    for (Eigen::Index j = 0; j < a.cols(); ++j) sum += static_cast<long double>(a(i, j)) * x[j];
    r[static_cast<std::size_t>(i)] = sum;
  }
  return r;
}

/// ||A x - b||_inf / (||A||_inf ||x||_inf): the normwise backward error.
double relative_residual(const Eigen::MatrixXd& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  long double largest = 0.0L;
  for (long double ri : residual(a, x, b)) largest = std::max(largest, std::abs(ri));
  const double a_norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  return static_cast<double>(largest) / (a_norm * x.cwiseAbs().maxCoeff());
}

/// Backward stability of LU with partial pivoting (Higham thm. 9.4): the
/// computed x solves (A + dA) x = b with |dA| <= gamma_3n |L| |U|, gamma_3n ~
/// 3 n eps. Partial pivoting keeps |l_ij| <= 1 and the growth of these
/// dominant-row (or random dense) matrices is small, so ||L| |U|| ~ ||A|| and
/// the residual is at most about 3 n eps; a block solve only shortens the
/// recurrences (blocks of s <= n states, off-diagonal sums of < n terms).
double residual_bound(int n) { return 3.0 * n * kEps; }

/// ||x1 - x2||_2 may not exceed ||A^-1||_2 (||r1||_2 + ||r2||_2): x1 - x2 =
/// A^-1 (r1 - r2) exactly, with r = A x - b. Each residual norm is enlarged by
/// the error bound of its long double accumulation, (n + 1) eps_ld (||A||_F
/// ||x|| + ||b||) (Higham eq. 3.5; the Frobenius norm bounds the 2-norm), and
/// the whole by a factor 2 for the relative errors of sigma_min (about cond(A)
/// eps, below 1e-12 here) and of the norms, each far below 1.
void check_forward_difference(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x1,
                              const Eigen::VectorXd& x2) {
  const double sigma_min = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues().minCoeff();
  const auto n = static_cast<double>(a.rows());
  const double eps_ld = static_cast<double>(std::numeric_limits<long double>::epsilon());
  auto enlarged_norm = [&](const Eigen::VectorXd& x) {
    long double sum = 0.0L;
    for (long double ri : residual(a, x, b)) sum += ri * ri;
    return static_cast<double>(std::sqrt(sum)) + (n + 1.0) * eps_ld * (a.norm() * x.norm() + b.norm());
  };
  const double bound = 2.0 * (enlarged_norm(x1) + enlarged_norm(x2)) / sigma_min;
  CHECK((x1 - x2).norm() <= bound);
}

// ---- 1. Planted block structure -------------------------------------------------

// 20 seeds: 20 different block orders, sizes and permutations, each solved once.
constexpr std::uint64_t kSeeds = 20;

TEST_CASE("the block triangular solver finds the planted blocks and solves to rounding") {
  Fixture f(60);
  REQUIRE(f.solver != nullptr);
  CHECK(SUNLinSolGetType(f.solver.get()) == SUNLINEARSOLVER_DIRECT);
  CHECK(SUNLinSolInitialize(f.solver.get()) == SUNLS_SUCCESS);
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    const Planted p = planted_matrix(seed);
    std::mt19937_64 rng(seed + 1000);  // the right-hand side: a stream apart from the matrix's
    const Eigen::VectorXd b = random_vector(60, rng);
    REQUIRE(f.setup(p.a) == SUNLS_SUCCESS);
    CHECK(SUNLinSolLastFlag(f.solver.get()) == SUNLS_SUCCESS);
    const BlockTriangularStats stats = f.stats();
    CHECK(stats.setups == static_cast<long>(seed));
    CHECK(stats.blocks == p.blocks);
    CHECK(stats.largest_block == 30);
    CHECK(stats.largest_block == p.largest);
    CHECK(stats.nonzeros == nonzeros(p.a));
    const Eigen::VectorXd x = f.solve(b);
    CHECK(relative_residual(p.a, x, b) <= residual_bound(60));
    const Eigen::VectorXd x_full = p.a.fullPivLu().solve(b);
    check_forward_difference(p.a, b, x, x_full);
  }
}

// ---- 2. Dense --------------------------------------------------------------------

TEST_CASE("a fully dense matrix is one block: plain LU of the whole matrix") {
  constexpr int n = 20;
  Fixture f(n);
  REQUIRE(f.solver != nullptr);
  std::mt19937_64 rng(7);  // any seed: a random dense matrix, pivoting at almost every step
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) a.col(j) = random_vector(n, rng);
  const Eigen::VectorXd b = random_vector(n, rng);
  REQUIRE(nonzeros(a) == n * n);  // a draw of exactly 0.0 (probability 2^-53 each) would split it
  REQUIRE(f.setup(a) == SUNLS_SUCCESS);
  CHECK(f.stats().blocks == 1);
  CHECK(f.stats().largest_block == n);
  CHECK(f.stats().nonzeros == n * n);
  const Eigen::VectorXd x = f.solve(b);
  CHECK(relative_residual(a, x, b) <= residual_bound(n));
  check_forward_difference(a, b, x, a.fullPivLu().solve(b));
}

// ---- 3. Diagonal -------------------------------------------------------------------

TEST_CASE("a diagonal matrix is n singletons, each solved by one correctly rounded division") {
  constexpr int n = 60;
  Fixture f(n);
  REQUIRE(f.solver != nullptr);
  std::mt19937_64 rng(11);  // any seed
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = 3.0 * nonzero_value(rng);  // magnitudes 0.3..3, both signs
  const Eigen::VectorXd b = random_vector(n, rng);
  REQUIRE(f.setup(Eigen::MatrixXd(d.asDiagonal())) == SUNLS_SUCCESS);
  CHECK(f.stats().blocks == n);
  CHECK(f.stats().largest_block == 1);
  CHECK(f.stats().nonzeros == n);
  // A 1 x 1 block has no elimination, no swap and no coupling: x_i is the IEEE
  // quotient b_i / d_i (correctly rounded), bit for bit what the test computes.
  const Eigen::VectorXd x = f.solve(b);
  for (int i = 0; i < n; ++i) {
    CAPTURE(i);
    CHECK(test::same_bits(x[i], b[i] / d[i]));
  }
}

// ---- Order -----------------------------------------------------------------------------

TEST_CASE("chains in either direction and one long cycle: the solve order and a deep search") {
  // 200 states: a depth-first path of 200 (the cycle), far more than the mission's 60.
  constexpr int n = 200;
  Fixture f(n);
  REQUIRE(f.solver != nullptr);
  // Unit diagonal, -1 beside it: x = all ones solves b = e_first exactly (every
  // step is 0 + 1 * 1 or 1 / 1), but only if the states are solved along the
  // chain; lower: x_i needs x_(i-1), upper: x_i needs x_(i+1).
  for (bool lower : {true, false}) {
    CAPTURE(lower);
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (int i = 1; i < n; ++i) {
      if (lower) {
        a(i, i - 1) = -1.0;
      } else {
        a(i - 1, i) = -1.0;
      }
    }
    b[lower ? 0 : n - 1] = 1.0;
    REQUIRE(f.setup(a) == SUNLS_SUCCESS);
    CHECK(f.stats().blocks == n);
    CHECK(f.stats().largest_block == 1);
    CHECK((f.solve(b).array() == 1.0).all());
  }
  // 2 I - (cyclic shift): one strongly connected component of all n states.
  Eigen::MatrixXd a = 2.0 * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) a(i, (i + 1) % n) = -1.0;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  REQUIRE(f.setup(a) == SUNLS_SUCCESS);
  CHECK(f.stats().blocks == 1);
  CHECK(f.stats().largest_block == n);
  CHECK(relative_residual(a, f.solve(b), b) <= residual_bound(n));
}

// ---- 4. Singular -----------------------------------------------------------------------

TEST_CASE("a singular matrix fails recoverably, naming the first column with a zero pivot") {
  constexpr int n = 6;
  Fixture f(n);
  REQUIRE(f.solver != nullptr);
  // 4 I + ones: every entry nonzero (one block); each principal submatrix of
  // size m is 4 I + ones too, eigenvalues 4 and 4 + m: nonsingular.
  const Eigen::MatrixXd dense = 4.0 * Eigen::MatrixXd::Identity(n, n) + Eigen::MatrixXd::Ones(n, n);

  SUBCASE("a zero row: that state needs nothing, a singleton with a zero pivot, solved first") {
    Eigen::MatrixXd a = dense;
    a.row(2).setZero();
    CHECK(f.setup(a) == SUNLS_LUFACT_FAIL);
    CHECK(SUNLinSolLastFlag(f.solver.get()) == 3);  // state 2, 1-based
    CHECK(f.stats().blocks == 2);                   // {2} and the other five
    CHECK(f.stats().largest_block == 5);
  }
  SUBCASE("a zero column: no state needs it, a singleton with a zero pivot, solved last") {
    Eigen::MatrixXd a = dense;
    a.col(4).setZero();
    CHECK(f.setup(a) == SUNLS_LUFACT_FAIL);  // after the nonsingular block of the other five
    CHECK(SUNLinSolLastFlag(f.solver.get()) == 5);
    CHECK(f.stats().blocks == 2);
  }
  SUBCASE("a zero diagonal singleton (structurally singular)") {
    Eigen::MatrixXd a = 2.0 * Eigen::MatrixXd::Identity(n, n);
    a(3, 3) = 0.0;
    a(2, 3) = 0.5;  // state 2 needs state 3, which needs nothing
    CHECK(f.setup(a) == SUNLS_LUFACT_FAIL);
    CHECK(SUNLinSolLastFlag(f.solver.get()) == 4);
    CHECK(f.stats().blocks == n);
  }
  SUBCASE("a singular pair: the second pivot is exactly zero after the row swap") {
    // Block {1, 4}: rows (1, 2) and (2, 4), rank 1. The pivot is the second
    // row (2 > 1), the multiplier 1/2, and 2 - 4/2 = 0 in local column 1: state 4.
    Eigen::MatrixXd a = 2.0 * Eigen::MatrixXd::Identity(n, n);
    a(1, 1) = 1.0;
    a(1, 4) = 2.0;
    a(4, 1) = 2.0;
    a(4, 4) = 4.0;
    CHECK(f.setup(a) == SUNLS_LUFACT_FAIL);
    CHECK(SUNLinSolLastFlag(f.solver.get()) == 5);
    CHECK(f.stats().blocks == 5);
    CHECK(f.stats().largest_block == 2);
  }
  SUBCASE("two equal columns inside an irreducible block, after a row swap") {
    // Block {1, 3, 5} (ascending within the block: local columns 0, 1, 2 are
    // states 1, 3, 5), its local columns 1 and 2 equal; singletons 0, 2, 4
    // with couplings 5 <- 0 and 2 <- 3. The coupling 5 <- 0 makes the search
    // from state 0 enter the block at state 5, so the search order (5 first)
    // differs from the documented ascending one. Elimination, exact in binary
    // (every multiplier a power of 2): column 0 pivots on local row 1 (4 > 2 >
    // 1), multipliers 1/4 and 1/2 leave rows (2, 2) and (1, 1); column 1
    // pivots on 2, multiplier 1/2 leaves 1 - 2/2 = 0 in column 2: state 5.
    const int states[3] = {1, 3, 5};
    const double block[3][3] = {{1.0, 2.25, 2.25}, {4.0, 1.0, 1.0}, {2.0, 1.5, 1.5}};
    Eigen::MatrixXd a = 2.0 * Eigen::MatrixXd::Identity(n, n);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a(states[r], states[c]) = block[r][c];
    }
    a(5, 0) = 0.5;
    a(2, 3) = 0.25;
    CHECK(f.setup(a) == SUNLS_LUFACT_FAIL);
    CHECK(SUNLinSolLastFlag(f.solver.get()) == 6);
    CHECK(f.stats().blocks == 4);
    CHECK(f.stats().largest_block == 3);
    // No factors after a failed setup: solve refuses instead of using half a factorisation.
    CHECK(SUNLinSolSolve(f.solver.get(), f.matrix.get(), f.x.get(), f.b.get(), 0.0) == SUNLS_ILL_INPUT);
  }
  // Recoverable: the next setup of a nonsingular matrix succeeds and solves.
  REQUIRE(f.setup(dense) == SUNLS_SUCCESS);
  CHECK(SUNLinSolLastFlag(f.solver.get()) == SUNLS_SUCCESS);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 6.0);
  CHECK(relative_residual(dense, f.solve(b), b) <= residual_bound(n));
}

TEST_CASE("a matrix of the wrong size is illegal input") {
  Fixture f(6);
  REQUIRE(f.solver != nullptr);
  const SunMatrixHandle wrong = make_dense_matrix(7, f.context.get());
  CHECK(SUNLinSolSetup(f.solver.get(), wrong.get()) == SUNLS_ILL_INPUT);
  CHECK(SUNLinSolLastFlag(f.solver.get()) == SUNLS_ILL_INPUT);
  CHECK(f.stats().setups == 0);  // not analysed
  CHECK(make_block_triangular_linear_solver(0, f.context.get()) == nullptr);
}

TEST_CASE("space reports the preallocated words") {
  constexpr long n = 60;
  Fixture f(static_cast<int>(n));
  REQUIRE(f.solver != nullptr);
  long reals = 0, integers = 0;
  REQUIRE(SUNLinSolSpace(f.solver.get(), &reals, &integers) == SUNLS_SUCCESS);
  // Reals: LU workspace n^2, off-diagonal values n (n - 1) / 2, work vector n.
  CHECK(reals == n * n + n * (n - 1) / 2 + n);
  // Integers: the pattern's rows and the block entries' sources and targets
  // n^2 each, the off-diagonal columns and sources n (n - 1) / 2 each, four
  // offset arrays of n + 1 (pattern columns, blocks, LU workspace,
  // off-diagonal rows), eleven arrays of n (Tarjan's five, perm, position,
  // block_of, pivots, the swapped right-hand side's rows, the off-diagonal
  // fill cursor) and the pattern mask, one 64-bit word a column for n <= 64.
  CHECK(integers == 3 * n * n + n * (n - 1) + 4 * (n + 1) + 11 * n + n);
}

// ---- No allocation -------------------------------------------------------------------

TEST_CASE("setup and solve allocate nothing, whatever the block structure") {
  Fixture f(60);
  REQUIRE(f.solver != nullptr);
  // The matrices (allocated before counting): planted blocks, n singletons
  // (the identity), one dense block, and a singular one (a zero row: the
  // failing path).
  std::mt19937_64 rng(5);  // any seed
  std::vector<Eigen::MatrixXd> matrices{planted_matrix(1).a, Eigen::MatrixXd::Identity(60, 60)};
  Eigen::MatrixXd dense(60, 60);
  for (int j = 0; j < 60; ++j) dense.col(j) = random_vector(60, rng);
  matrices.push_back(dense);
  dense.row(7).setZero();
  matrices.push_back(dense);
  const Eigen::VectorXd b = random_vector(60, rng);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(f.b.get()), 60) = b;
  int results[4][2] = {};
  const long before = g_allocations;
  for (std::size_t k = 0; k < matrices.size(); ++k) {
    Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(f.matrix.get()), 60, 60) = matrices[k];
    results[k][0] = SUNLinSolSetup(f.solver.get(), f.matrix.get());
    results[k][1] = SUNLinSolSolve(f.solver.get(), f.matrix.get(), f.x.get(), f.b.get(), 0.0);
  }
  const long allocations = g_allocations - before;
  CHECK(allocations == 0);
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(results[k][0] == SUNLS_SUCCESS);
    CHECK(results[k][1] == SUNLS_SUCCESS);
  }
  CHECK(results[3][0] == SUNLS_LUFACT_FAIL);
  CHECK(results[3][1] == SUNLS_ILL_INPUT);  // no factors to solve with
}

// ---- Pattern reuse -------------------------------------------------------------------------

/// a with row i scaled by a factor in [0.5, 2] (seeded): the same pattern,
/// other values, still a column permutation of a row diagonally dominant matrix.
Eigen::MatrixXd rows_scaled(const Eigen::MatrixXd& a, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> factor(0.5, 2.0);
  Eigen::MatrixXd scaled = a;
  for (Eigen::Index i = 0; i < a.rows(); ++i) scaled.row(i) *= factor(rng);
  return scaled;
}

/// The solution of a x = b by a new solver, whose only setup analyses a.
Eigen::VectorXd fresh_solution(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  Fixture fresh(static_cast<int>(a.rows()));
  REQUIRE(fresh.solver != nullptr);
  REQUIRE(fresh.setup(a) == SUNLS_SUCCESS);
  CHECK(fresh.stats().analyses == 1);
  return fresh.solve(b);
}

void check_same_bits(const Eigen::VectorXd& x, const Eigen::VectorXd& expected) {
  REQUIRE(x.size() == expected.size());
  int differing = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) differing += test::same_bits(x[i], expected[i]) ? 0 : 1;
  CHECK(differing == 0);
}

TEST_CASE("a setup with the last pattern reuses its analysis: the same bits as a fresh analysis") {
  Fixture f(60);
  REQUIRE(f.solver != nullptr);
  const Planted first = planted_matrix(1), second = planted_matrix(2);  // test 1's seeds: other patterns
  REQUIRE(nonzeros(first.a) != nonzeros(second.a));
  std::mt19937_64 rng(77);  // any seed
  const Eigen::VectorXd b = random_vector(60, rng);
  // Where the pattern of `second` has a zero: -0.0 there is still a zero (same pattern).
  Eigen::Index zero_row = 0, zero_col = 0;
  while (second.a(zero_row, zero_col) != 0.0) ++zero_row;  // column 0 is mostly zero (10-20 % filled)
  Eigen::MatrixXd signed_zero = rows_scaled(second.a, 13);
  signed_zero(zero_row, zero_col) = -0.0;
  struct Step {
    Eigen::MatrixXd a;
    const Planted* planted;
    long analyses;  ///< cumulative, after this setup
  };
  const std::vector<Step> steps{
      {first.a, &first, 1},                       // the first setup analyses
      {rows_scaled(first.a, 11), &first, 1},      // same pattern, other values: reused
      {rows_scaled(first.a, 12), &first, 1},      // and again
      {second.a, &second, 2},                     // a new pattern: analysed
      {signed_zero, &second, 2},                  // -0.0 where second has 0.0: reused
      {first.a, &first, 3},                       // back to the first pattern: analysed again
  };
  for (std::size_t k = 0; k < steps.size(); ++k) {
    CAPTURE(k);
    const Step& step = steps[k];
    REQUIRE(f.setup(step.a) == SUNLS_SUCCESS);
    const BlockTriangularStats stats = f.stats();
    CHECK(stats.setups == static_cast<long>(k + 1));
    CHECK(stats.analyses == step.analyses);
    CHECK(stats.blocks == step.planted->blocks);
    CHECK(stats.largest_block == step.planted->largest);
    CHECK(stats.nonzeros == nonzeros(step.a));
    const Eigen::VectorXd x = f.solve(b);
    CHECK(relative_residual(step.a, x, b) <= residual_bound(60));
    check_same_bits(x, fresh_solution(step.a, b));
  }
}

TEST_CASE("a failed factorisation keeps the analysis: the next setup of its pattern reuses it") {
  constexpr int n = 6;
  Fixture f(n);
  REQUIRE(f.solver != nullptr);
  // All entries nonzero (one block), rank 1: the second pivot is exactly zero.
  const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(n, n);
  CHECK(f.setup(ones) == SUNLS_LUFACT_FAIL);
  CHECK(f.stats().analyses == 1);
  const Eigen::MatrixXd dense = 4.0 * Eigen::MatrixXd::Identity(n, n) + ones;  // the same pattern
  REQUIRE(f.setup(dense) == SUNLS_SUCCESS);
  CHECK(f.stats().setups == 2);
  CHECK(f.stats().analyses == 1);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 6.0);
  check_same_bits(f.solve(b), fresh_solution(dense, b));
  // An illegal matrix is no setup: neither counted nor analysed, the factors kept.
  const SunMatrixHandle wrong = make_dense_matrix(n + 1, f.context.get());
  CHECK(SUNLinSolSetup(f.solver.get(), wrong.get()) == SUNLS_ILL_INPUT);
  CHECK(f.stats().setups == 2);
  CHECK(f.stats().analyses == 1);
}

// ---- Bit for bit: the documented arithmetic --------------------------------------------------

/// The documented factorisation and solve of one dense block, written plainly
/// (one column a step): Gaussian elimination with row partial pivoting (the
/// first largest |a|), multipliers by division, the rank-1 update skipping
/// u_kj == 0; then the row swaps, the unit lower and the upper triangular
/// solves by columns.
Eigen::VectorXd textbook_lu_solve(Eigen::MatrixXd a, Eigen::VectorXd r) {
  const Eigen::Index n = a.rows();
  std::vector<Eigen::Index> pivots(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index p = k;
    for (Eigen::Index i = k + 1; i < n; ++i) {
      if (std::abs(a(i, k)) > std::abs(a(p, k))) p = i;
    }
    pivots[static_cast<std::size_t>(k)] = p;
    REQUIRE(a(p, k) != 0.0);
    a.row(k).swap(a.row(p));
    for (Eigen::Index i = k + 1; i < n; ++i) a(i, k) /= a(k, k);
    for (Eigen::Index j = k + 1; j < n; ++j) {
      if (a(k, j) == 0.0) continue;
      for (Eigen::Index i = k + 1; i < n; ++i) a(i, j) -= a(i, k) * a(k, j);
    }
  }
  for (Eigen::Index k = 0; k < n; ++k) std::swap(r[k], r[pivots[static_cast<std::size_t>(k)]]);
  for (Eigen::Index k = 0; k < n; ++k) {
    for (Eigen::Index i = k + 1; i < n; ++i) r[i] -= a(i, k) * r[k];
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    r[k] /= a(k, k);
    for (Eigen::Index i = 0; i < k; ++i) r[i] -= a(i, k) * r[k];
  }
  return r;
}

TEST_CASE("one dense block of any size solves bit for bit as the plain column-by-column LU") {
  // Sizes 1 to 9 and two larger ones, odd and even (the solve takes two
  // columns a pass: the last column of an odd or even count alone or paired).
  for (int n : {1, 2, 3, 4, 5, 6, 7, 8, 9, 20, 35}) {
    CAPTURE(n);
    Fixture f(n);
    REQUIRE(f.solver != nullptr);
    std::mt19937_64 rng(static_cast<std::uint64_t>(100 + n));  // any seed
    Eigen::MatrixXd a(n, n);
    for (int j = 0; j < n; ++j) a.col(j) = random_vector(n, rng);
    const Eigen::VectorXd b = random_vector(n, rng);
    REQUIRE(nonzeros(a) == n * n);
    REQUIRE(f.setup(a) == SUNLS_SUCCESS);
    CHECK(f.stats().blocks == 1);
    check_same_bits(f.solve(b), textbook_lu_solve(a, b));
  }
}

// ---- 5. Aliasing -------------------------------------------------------------------------

TEST_CASE("solving in place (x == b) gives the same bits as separate vectors") {
  Fixture f(60);
  REQUIRE(f.solver != nullptr);
  const Planted p = planted_matrix(3);  // any of test 1's seeds
  std::mt19937_64 rng(42);  // any seed
  const Eigen::VectorXd b = random_vector(60, rng);
  REQUIRE(f.setup(p.a) == SUNLS_SUCCESS);
  const Eigen::VectorXd separate = f.solve(b);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(f.b.get()), 60) = b;
  REQUIRE(SUNLinSolSolve(f.solver.get(), f.matrix.get(), f.b.get(), f.b.get(), 0.0) == SUNLS_SUCCESS);
  const double* in_place = N_VGetArrayPointer(f.b.get());
  for (int i = 0; i < 60; ++i) {
    CAPTURE(i);
    CHECK(test::same_bits(in_place[i], separate[i]));
  }
}

// ---- 7. Against EigenDenseLinearSolver ---------------------------------------------------

TEST_CASE("the block triangular and the Eigen dense solver agree within the rounding bound") {
  Fixture blocks(60), dense(60, make_eigen_dense_linear_solver);
  REQUIRE(blocks.solver != nullptr);
  REQUIRE(dense.solver != nullptr);
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {  // test 1's matrices
    CAPTURE(seed);
    const Planted p = planted_matrix(seed);
    std::mt19937_64 rng(seed + 1000);
    const Eigen::VectorXd b = random_vector(60, rng);
    REQUIRE(blocks.setup(p.a) == SUNLS_SUCCESS);
    REQUIRE(dense.setup(p.a) == SUNLS_SUCCESS);
    const Eigen::VectorXd x_blocks = blocks.solve(b), x_dense = dense.solve(b);
    CHECK(relative_residual(p.a, x_dense, b) <= residual_bound(60));
    check_forward_difference(p.a, b, x_blocks, x_dense);
  }
}

// ---- 6. Through CVODE ----------------------------------------------------------------------

/// y' = A y for the system below (user data: the matrix A).
int linear_rhs(realtype, N_Vector y, N_Vector ydot, void* user_data) {
  const auto& a = *static_cast<const Eigen::MatrixXd*>(user_data);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), a.rows()) =
      a * Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), a.rows());
  return 0;
}

// States, scattered so that the permutation is not the identity.
constexpr int kQ1 = 0, kW = 1, kP2 = 2, kU = 3, kP1 = 4, kQ2 = 5;
// u' = -lambda u: a decay 1e4 times faster than the run (stiff: BDF needs Newton).
constexpr double kLambda = 1e4;
// (p_k, q_k)' = [[-mu_k, omega_k], [-omega_k, -mu_k]] (p_k, q_k): damped
// oscillators, one slow (1.5 periods in the run) and one fast and stiff.
constexpr double kMu[2] = {1.0, 100.0}, kOmega[2] = {3.0, 20.0};
// w' = -kappa w + c_1 p_1 + c_2 p_2 + d u: driven one way by the three others
// (weights that give each a visible share of w).
constexpr double kKappa = 10.0, kC[2] = {2.0, 50.0}, kD = 1e3;

Eigen::MatrixXd driven_system() {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6, 6);
  a(kU, kU) = -kLambda;
  const int p[2] = {kP1, kP2}, q[2] = {kQ1, kQ2};
  for (int k = 0; k < 2; ++k) {
    a(p[k], p[k]) = -kMu[k];
    a(p[k], q[k]) = kOmega[k];
    a(q[k], p[k]) = -kOmega[k];
    a(q[k], q[k]) = -kMu[k];
    a(kW, p[k]) = kC[k];
  }
  a(kW, kW) = -kKappa;
  a(kW, kU) = kD;
  return a;
}

/// The closed form: z_k = p_k + i q_k obeys z_k' = sigma_k z_k, sigma_k = -mu_k
/// - i omega_k, so z_k = z_k(0) e^(sigma_k t); w is its initial value's decay
/// plus, for each forcing F e^(s t), the response F (e^(s t) - e^(-kappa t)) / (s
/// + kappa) (w' + kappa w = F e^(s t), w(0) = 0), real parts taken.
Eigen::VectorXd driven_solution(const Eigen::VectorXd& y0, double t) {
  Eigen::VectorXd y(6);
  const double decay_w = std::exp(-kKappa * t);
  y[kU] = y0[kU] * std::exp(-kLambda * t);
  y[kW] = y0[kW] * decay_w + kD * y0[kU] * (std::exp(-kLambda * t) - decay_w) / (kKappa - kLambda);
  const int p[2] = {kP1, kP2}, q[2] = {kQ1, kQ2};
  for (int k = 0; k < 2; ++k) {
    const std::complex<double> sigma(-kMu[k], -kOmega[k]), z0(y0[p[k]], y0[q[k]]);
    const std::complex<double> z = z0 * std::exp(sigma * t);
    y[p[k]] = z.real();
    y[q[k]] = z.imag();
    y[kW] += kC[k] * (z0 * (std::exp(sigma * t) - decay_w) / (sigma + kKappa)).real();
  }
  return y;
}

struct DrivenRun {
  std::vector<Eigen::VectorXd> outputs;  ///< at t = 0.5, 1, ..., 5
  long steps = 0;
  long linear_setups = 0;
  BlockTriangularStats stats{0, 0, 0, 0, 0};
};

constexpr double kRtol = 1e-8, kAtol = 1e-12;  // the other CVODE tests' tolerances

/// BDF on the driven system with the given linear solver (CVODE's difference
/// quotient Jacobian: an entry A(i,j) = 0 gives exactly 0 in M, f_i does not
/// change with y_j).
DrivenRun run_driven(MakeSolver make, const Eigen::VectorXd& y0) {
  Eigen::MatrixXd a = driven_system();
  const SunContextHandle context = make_sun_context();
  const NVectorHandle y = make_serial_vector(6, context.get());
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y.get()), 6) = y0;
  const SunMatrixHandle m = make_dense_matrix(6, context.get());
  const SunLinearSolverHandle ls(make(6, context.get()));
  REQUIRE(ls != nullptr);
  const CvodeMemoryHandle cvode = make_cvode_memory(CV_BDF, context.get());
  void* mem = cvode.get();
  REQUIRE(CVodeInit(mem, linear_rhs, 0.0, y.get()) == CV_SUCCESS);
  REQUIRE(CVodeSetUserData(mem, &a) == CV_SUCCESS);
  REQUIRE(CVodeSStolerances(mem, kRtol, kAtol) == CV_SUCCESS);
  REQUIRE(CVodeSetMaxNumSteps(mem, 100000) == CV_SUCCESS);  // never the limit: a few hundred steps
  REQUIRE(CVodeSetLinearSolver(mem, ls.get(), m.get()) == CV_SUCCESS);
  DrivenRun run;
  for (int k = 1; k <= 10; ++k) {
    realtype t = 0.0;
    REQUIRE(CVode(mem, 0.5 * k, y.get(), &t, CV_NORMAL) == CV_SUCCESS);
    run.outputs.emplace_back(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y.get()), 6));
  }
  REQUIRE(CVodeGetNumSteps(mem, &run.steps) == CV_SUCCESS);
  REQUIRE(CVodeGetNumLinSolvSetups(mem, &run.linear_setups) == CV_SUCCESS);
  if (make == make_block_triangular_linear_solver) run.stats = block_triangular_stats(ls.get());
  return run;
}

TEST_CASE("BDF with the block triangular solver follows a stiff driven system to its closed form") {
  Eigen::VectorXd y0(6);
  y0[kU] = 1.0;
  y0[kP1] = 1.0;
  y0[kQ1] = 0.5;
  y0[kP2] = -1.0;
  y0[kQ2] = 2.0;
  y0[kW] = 0.3;
  const DrivenRun run = run_driven(make_block_triangular_linear_solver, y0);
  // Blocks {u}, {p1, q1}, {p2, q2}, {w}; nonzeros: 6 diagonal, 2 x 2 inside the
  // oscillators, 3 couplings into w.
  CHECK(run.stats.blocks == 4);
  CHECK(run.stats.largest_block == 2);
  CHECK(run.stats.nonzeros == 13);
  CHECK(run.stats.setups == run.linear_setups);
  // Amplitude of each component over the run: an oscillator's error, made
  // while it was large, is carried through its zero crossings, so CVODE's
  // relative tolerance applies to the amplitude, not to the current value.
  Eigen::VectorXd amplitude = y0.cwiseAbs();
  for (int k = 1; k <= 10; ++k) amplitude = amplitude.cwiseMax(driven_solution(y0, 0.5 * k).cwiseAbs());
  for (int k = 1; k <= 10; ++k) {
    const double t = 0.5 * k;
    CAPTURE(t);
    const Eigen::VectorXd exact = driven_solution(y0, t);
    for (int i = 0; i < 6; ++i) {
      CAPTURE(i);
      // The global-error bound of the other CVODE tests: 100 local tolerances.
      CHECK(std::abs(run.outputs[static_cast<std::size_t>(k - 1)][i] - exact[i]) <=
            100.0 * (kRtol * amplitude[i] + kAtol));
    }
  }
  // The Newton iterates differ from the dense LU's by rounding only: the same
  // number of steps to within a few, as the Eigen and SUNDIALS solvers in
  // eigen_dense_linear_solver_test.
  const DrivenRun dense = run_driven(make_eigen_dense_linear_solver, y0);
  INFO("steps: block_triangular " << run.steps << ", eigen_lu " << dense.steps);
  CHECK(std::abs(run.steps - dense.steps) <= 3);
}

}  // namespace
}  // namespace rlvsim
