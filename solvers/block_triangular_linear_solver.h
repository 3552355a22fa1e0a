#pragma once
// BlockTriangularLinearSolver: a SUNLinearSolver (SUNDIALS' generic direct
// linear solver interface) for CVODE's dense Newton matrix M = I - gamma J
// that factors only the diagonal blocks of M's block lower triangular form.
//
// Why: on the WBRV mission (60 states) M has 300-500 nonzeros of 3600, and its
// strongly connected components are one block of 23-39 states plus ~15 2x2
// blocks and ~10 singletons. Dense LU of the whole matrix
// (solvers/eigen_dense_linear_solver.h) was the largest single cost of the
// run (docs/performance.md, Linear algebra); the diagonal blocks cost a
// fraction of that (LU is cubic in the block size). It is the same
// mathematics: a symmetric permutation P M P^T that is block lower
// triangular, whose determinant is the product of its diagonal blocks', so M
// is singular exactly when one of its blocks is; factoring the blocks is an
// exact factorisation of the same matrix up to rounding.
//
// Method, at every setup (the pattern may change from one setup to the next):
//   1. pattern: the entries of M that are != 0.0 (a NaN counts as nonzero,
//      -0.0 as zero), a bit mask of 64 rows a word (SSE2 compares, sixteen
//      entries a step, where available), listed by column; graph: edge i -> j
//      when M(i,j) != 0, i != j ("row i needs x_j"). When the mask equals the
//      last analysed one (on the mission, almost every setup after the
//      first), steps 2. and 4.'s placement depend on nothing else and are
//      kept: the setup only gathers the values into the kept places and
//      factors, the same arithmetic on the same values as a fresh analysis;
//   2. strongly connected components by Tarjan's algorithm (R. Tarjan, "Depth-
//      first search and linear graph algorithms", SIAM J. Comput. 1(2), 1972),
//      iterative (an explicit stack, no recursion, so no depth limit). Tarjan
//      emits a component only after every component it reaches, so on the
//      graph "i -> j: row i needs x_j" it emits sink components first, which is
//      the solve order. It runs here on the transposed graph (j -> i), whose
//      edges are the nonzero rows of column j, read contiguously from the
//      column-major matrix; the components are the same and come in the
//      reverse order, so they are placed from the back of the permutation.
//      The components are the diagonal blocks of the block triangular form (I. S.
//      Duff and J. K. Reid, "An implementation of Tarjan's algorithm for the
//      block triangularization of a matrix", ACM TOMS 4(2), 1978). No
//      maximum-transversal step: M's diagonal is nonzero in practice, and a
//      zero diagonal is harmless (the blocks are then coarser than Duff's,
//      never wrong: row pivoting inside a block handles it). Within a block the
//      states keep their ascending original order, so the permutation does not
//      depend on the order of the depth-first search, and a matrix that is one
//      block is factored as plain LU of the whole matrix in its original order;
//   3. each diagonal block is gathered into contiguous column-major workspace
//      and factored in place by Gaussian elimination with row partial pivoting
//      (G. H. Golub and C. F. Van Loan, Matrix Computations, 4th ed., alg.
//      3.4.1; pivot: the largest |a| in the column, the first row on a tie).
//      The inner loops run over contiguous columns, so the compiler vectorises
//      them; an update column whose u_kj is exactly zero is skipped, which
//      changes no result for finite factors. An exact zero pivot stops the
//      setup: last_flag = the 1-based original index of that column, and setup
//      returns SUNLS_LUFACT_FAIL, a recoverable failure (CVODE retries with a
//      smaller step), as SUNLinSol_Dense does; solve then refuses
//      (SUNLS_ILL_INPUT) until a setup succeeds;
//   4. the off-diagonal entries (row in block k, column in an earlier block)
//      are stored compactly: CSR by permuted row, each entry its column in
//      permuted order and its value. The analysis records where each entry
//      of M goes (block workspace or CSR slot), so that a setup with the same
//      pattern is a zero fill and one gather.
// solve(A, x, b): block forward substitution with the last factorisation: for
//   each block in solve order, r = b_block - sum(offdiag * x_earlier), then
//   x_block = LU^-1 r (the same row swaps, unit lower and upper triangular
//   solves as SUNDIALS' denseGETRS; two columns a pass over r, each entry
//   seeing the same operations in the same order as one column a pass; a
//   singleton is one division). b is read (permuted) into a work vector, and
//   x written from it only at the end, so x and b may be the same vector. A
//   is not read.
//
// Protocol (SUNDIALS 6.4 user guide, "The SUNLinearSolver API"): a direct
// solver (SUNLINEARSOLVER_DIRECT). setup(A) needs a SUNDenseMatrix
// (SUNMATRIX_DENSE, column-major SUNDenseMatrix_Data) of size n x n, else it
// returns SUNLS_ILL_INPUT (last_flag too), as EigenDenseLinearSolver does.
// Works with any serial N_Vector.
//
// No heap allocation after construction: every buffer (pattern and its mask,
// Tarjan's stacks, permutation, block offsets, block LU workspace of n^2
// doubles at most, the entries' places, pivots, off-diagonal entries, work
// vector) is sized once by make_block_triangular_linear_solver; space()
// reports those words.

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace rlvsim {

/// A new solver for n x n systems (SUNLinSolFree destroys it); nullptr on failure.
SUNLinearSolver make_block_triangular_linear_solver(sunindextype n, SUNContext context);

/// What the solver found. setups: calls of setup with a valid matrix (a
/// SUNDenseMatrix of size n), a failed factorisation included, cumulative;
/// analyses: those of them whose pattern differed from the last one analysed
/// (the first included), which ran the analysis (Tarjan, order, placement);
/// the rest reused it. The
/// others are of the last such setup (0 before the first): blocks, the number
/// of diagonal blocks (strongly connected components); largest_block, the size
/// of the largest; nonzeros, the entries != 0.0 of the whole matrix, diagonal
/// included.
struct BlockTriangularStats {
  long setups;
  long analyses;
  int blocks;
  int largest_block;
  int nonzeros;
};

/// The statistics of s. Precondition: s was made by make_block_triangular_linear_solver.
BlockTriangularStats block_triangular_stats(SUNLinearSolver s);

}  // namespace rlvsim
