#include "solvers/block_triangular_linear_solver.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "solvers/direct_linear_solver.h"

namespace rlvsim {
namespace {

using Index = sunindextype;

/// A vector of `size` elements (sizes are Index, vectors count in size_t).
template <class T>
std::vector<T> sized(Index size) {
  return std::vector<T>(static_cast<std::size_t>(size));
}
/// v[i] for an Index i.
template <class T>
T& at(std::vector<T>& v, Index i) {
  return v[static_cast<std::size_t>(i)];
}
template <class T>
const T& at(const std::vector<T>& v, Index i) {
  return v[static_cast<std::size_t>(i)];
}

/// Every buffer of one solver, sized once for n x n (the bounds in brackets).
struct Content {
  explicit Content(Index size)
      : n(size),
        words((size + 63) / 64),
        mask(sized<std::uint64_t>(size * ((size + 63) / 64))),
        pattern_start(sized<Index>(size + 1)),
        pattern_rows(sized<Index>(size * size)),
        dfs_index(sized<Index>(size)),
        lowlink(sized<Index>(size)),
        tarjan_stack(sized<Index>(size)),
        call_vertex(sized<Index>(size)),
        call_edge(sized<Index>(size)),
        perm(sized<Index>(size)),
        position(sized<Index>(size)),
        block_of(sized<Index>(size)),
        block_start(sized<Index>(size + 1)),
        lu_start(sized<Index>(size + 1)),
        lu(sized<double>(size * size)),
        lu_source(sized<Index>(size * size)),
        lu_target(sized<Index>(size * size)),
        pivots(sized<Index>(size)),
        rhs_row(sized<Index>(size)),
        offdiag_start(sized<Index>(size + 1)),
        offdiag_fill(sized<Index>(size)),
        offdiag_column(sized<Index>(std::max<Index>(1, size * (size - 1) / 2))),
        offdiag_value(sized<double>(std::max<Index>(1, size * (size - 1) / 2))),
        offdiag_source(sized<Index>(std::max<Index>(1, size * (size - 1) / 2))),
        work(sized<double>(size)) {}

  Index n;
  Index words;  ///< 64-bit words of one column's pattern mask
  // The last analysed pattern: bit r % 64 of mask[j * words + r / 64] is M(r,j) != 0.0 [n * words].
  std::vector<std::uint64_t> mask;
  // Pattern, by column (the transposed graph): the rows i with M(i,j) != 0 of
  // column j are pattern_rows[pattern_start[j] .. pattern_start[j+1]) [n^2].
  std::vector<Index> pattern_start, pattern_rows;
  // Tarjan: discovery index (-1: not visited), lowlink, the stack of visited
  // vertices not yet in a component, and the depth-first path with each
  // vertex's next edge (the explicit stack that replaces recursion) [n each].
  std::vector<Index> dfs_index, lowlink, tarjan_stack, call_vertex, call_edge;
  // Block form: perm[p] = the original index at permuted position p,
  // position[i] = p, block_of[i] = the block of original index i (-1 during
  // Tarjan: not yet in a component); block k is permuted positions
  // block_start[k] .. block_start[k+1), its LU lu[lu_start[k] ..) [n^2 doubles].
  std::vector<Index> perm, position, block_of, block_start, lu_start;
  std::vector<double> lu;
  // The entries of M in the blocks: lu[lu_target[e]] = M's data[lu_source[e]]
  // for e < lu_entries, every other entry of the LU workspace zero [n^2 each].
  std::vector<Index> lu_source, lu_target;
  std::vector<Index> pivots;  ///< pivots[p]: the row (local to its block) swapped with local row p
  /// The block's row swaps applied to the permuted rows: the right-hand side
  /// of permuted row rhs_row[p] is entry p of the swapped one (solve reads it
  /// there, so that it swaps nothing).
  std::vector<Index> rhs_row;
  // Off-diagonal entries, CSR by permuted row p: offdiag_start[p] ..
  // offdiag_start[p+1); columns in permuted order, ascending within a row. An
  // entry pairs two states of different blocks, in one direction only (the
  // form is triangular), so there are at most n (n - 1) / 2.
  std::vector<Index> offdiag_start, offdiag_fill, offdiag_column;
  std::vector<double> offdiag_value;
  std::vector<Index> offdiag_source;  ///< offdiag_value[s] = M's data[offdiag_source[s]]
  std::vector<double> work;  ///< the permuted right-hand side, then the permuted solution

  Index blocks = 0;
  Index lu_entries = 0;       ///< entries of M inside the blocks
  Index offdiag_entries = 0;  ///< entries of M outside them
  bool analysed = false;      ///< mask and everything derived from it describe the last valid setup's pattern
  bool factored = false;  ///< the last setup succeeded: solve may use its factors
  BlockTriangularStats stats{0, 0, 0, 0, 0};
  sunindextype last_flag = 0;
};

Content* content_of(SUNLinearSolver s) { return static_cast<Content*>(s->content); }

// ---- 1. Pattern -------------------------------------------------------------

/// Bit r of the result: column[r] != 0.0 (true for a NaN, false for -0.0),
/// for r < count <= 64.
std::uint64_t nonzero_bits(const double* column, Index count) {
  std::uint64_t bits = 0;
  Index r = 0;
#if defined(__SSE2__)
  // Four entries a step (the scan reads all n^2 entries, a tenth of them
  // nonzero: at one compare and branch each it cost as much as the LU): two
  // unordered-or-unequal compares, the low halves of their 64-bit lanes
  // shuffled together, one mask of the four sign bits.
  const __m128d zero = _mm_setzero_pd();
  // Sixteen entries a step: the four-entry masks of 32-bit lanes packed
  // (saturating: all ones stay all ones) to 16 then 8 bits an entry, one
  // byte mask of 16 entries.
  auto four_lanes = [zero](const double* x) {
    const __m128 low = _mm_castpd_ps(_mm_cmpneq_pd(_mm_loadu_pd(x), zero));
    const __m128 high = _mm_castpd_ps(_mm_cmpneq_pd(_mm_loadu_pd(x + 2), zero));
    return _mm_castps_si128(_mm_shuffle_ps(low, high, _MM_SHUFFLE(2, 0, 2, 0)));
  };
  for (; r + 16 <= count; r += 16) {
    const __m128i first = _mm_packs_epi32(four_lanes(column + r), four_lanes(column + r + 4));
    const __m128i second = _mm_packs_epi32(four_lanes(column + r + 8), four_lanes(column + r + 12));
    const int sixteen = _mm_movemask_epi8(_mm_packs_epi16(first, second));
    bits |= static_cast<std::uint64_t>(static_cast<unsigned>(sixteen)) << r;
  }
  for (; r + 4 <= count; r += 4) {
    const __m128 low = _mm_castpd_ps(_mm_cmpneq_pd(_mm_loadu_pd(column + r), zero));
    const __m128 high = _mm_castpd_ps(_mm_cmpneq_pd(_mm_loadu_pd(column + r + 2), zero));
    const int four = _mm_movemask_ps(_mm_shuffle_ps(low, high, _MM_SHUFFLE(2, 0, 2, 0)));
    bits |= static_cast<std::uint64_t>(four) << r;
  }
#endif
  for (; r < count; ++r) bits |= static_cast<std::uint64_t>(column[r] != 0.0 ? 1 : 0) << r;
  return bits;
}

/// Stores the pattern of a in the mask, 64 rows a word; true when it differs
/// from the mask's previous content (or there was none: not analysed).
bool update_mask(Content& c, const double* a) {
  const Index n = c.n;
  const Index words = c.words;
  std::uint64_t* mask = c.mask.data();
  bool changed = !c.analysed;
  for (Index j = 0; j < n; ++j) {
    const double* column = a + j * n;
    for (Index w = 0; w < words; ++w) {
      const Index base = w * 64;
      const std::uint64_t bits = nonzero_bits(column + base, std::min<Index>(64, n - base));
      std::uint64_t& stored = mask[j * words + w];
      changed |= stored != bits;
      stored = bits;
    }
  }
  return changed;
}

/// Lists the rows of each column with a nonzero entry, diagonal included (a
/// self-loop changes nothing in Tarjan), from the mask: its set bits.
void read_pattern(Content& c) {
  const Index n = c.n;
  const Index words = c.words;
  const std::uint64_t* mask = c.mask.data();
  Index* start = c.pattern_start.data();
  Index* rows = c.pattern_rows.data();
  Index count = 0;
  for (Index j = 0; j < n; ++j) {
    start[j] = count;
    for (Index w = 0; w < words; ++w) {
      for (std::uint64_t bits = mask[j * words + w]; bits != 0; bits &= bits - 1) {
        rows[count++] = w * 64 + std::countr_zero(bits);
      }
    }
  }
  start[n] = count;
}

// ---- 2. Strongly connected components (Tarjan 1972, iterative) --------------

/// State of one run of Tarjan's algorithm over all vertices.
struct TarjanState {
  Index counter = 0;      ///< the next discovery index
  Index stack_top = 0;    ///< size of tarjan_stack
  Index depth = 0;        ///< size of the depth-first path (call_vertex, call_edge)
  Index fill = 0;         ///< components are placed in perm from the back: perm[fill ..) is done
  Index emitted = 0;      ///< components found so far
};

void discover(Content& c, TarjanState& t, Index v) {
  at(c.dfs_index, v) = t.counter;
  at(c.lowlink, v) = t.counter;
  ++t.counter;
  at(c.tarjan_stack, t.stack_top++) = v;
  at(c.call_vertex, t.depth) = v;
  at(c.call_edge, t.depth) = at(c.pattern_start, v);
  ++t.depth;
}

/// Pops the component whose root is v off Tarjan's stack into perm (from the
/// back; the order within it is fixed later) and records where it starts.
void emit_component(Content& c, TarjanState& t, Index v) {
  Index* stack = c.tarjan_stack.data();
  Index w = -1;
  do {
    w = stack[--t.stack_top];
    at(c.block_of, w) = t.emitted;
    at(c.perm, --t.fill) = w;
  } while (w != v);
  // Emission order for now; order_blocks turns it into solve order.
  at(c.block_start, t.emitted) = t.fill;
  ++t.emitted;
}

/// Depth-first search from root with an explicit stack: each path entry is a
/// vertex and its next edge, so a "return" is a pop and the caller's lowlink
/// update happens after it, as in Tarjan's recursive formulation.
void search_from(Content& c, TarjanState& t, Index root) {
  const Index* start = c.pattern_start.data();
  const Index* rows = c.pattern_rows.data();
  Index* index = c.dfs_index.data();
  Index* low = c.lowlink.data();
  const Index* block_of = c.block_of.data();
  discover(c, t, root);
  while (t.depth > 0) {
    const Index v = at(c.call_vertex, t.depth - 1);
    Index& edge = at(c.call_edge, t.depth - 1);
    if (edge < start[v + 1]) {
      const Index w = rows[edge++];
      if (index[w] < 0) {
        discover(c, t, w);
      } else if (block_of[w] < 0) {
        // Visited and in no component yet: w is on Tarjan's stack.
        low[v] = std::min(low[v], index[w]);
      }
      continue;
    }
    --t.depth;
    if (low[v] == index[v]) emit_component(c, t, v);
    if (t.depth > 0) {
      const Index parent = at(c.call_vertex, t.depth - 1);
      low[parent] = std::min(low[parent], low[v]);
    }
  }
}

/// The components in emission order (for the transposed graph: sources of
/// "row i needs x_j" first), placed in perm from the back.
void find_components(Content& c) {
  std::fill(c.dfs_index.begin(), c.dfs_index.end(), Index{-1});
  std::fill(c.block_of.begin(), c.block_of.end(), Index{-1});
  TarjanState t;
  t.fill = c.n;
  for (Index v = 0; v < c.n; ++v) {
    if (at(c.dfs_index, v) < 0) search_from(c, t, v);
  }
  c.blocks = t.emitted;
}

// ---- Block order ------------------------------------------------------------

/// Ascending original order within [first, last) (insertion sort: a block is
/// small, and this does not allocate).
void sort_ascending(Index* first, Index* last) {
  for (Index* p = first + 1; p < last; ++p) {
    const Index value = *p;
    Index* q = p;
    for (; q > first && *(q - 1) > value; --q) *q = *(q - 1);
    *q = value;
  }
}

/// Turns emission order into solve order (the last emitted component sits at
/// the front of perm: block 0), sorts each block, and fills position,
/// block_of (solve order) and the LU offsets.
void order_blocks(Content& c) {
  const Index blocks = c.blocks;
  Index* start = c.block_start.data();
  std::reverse(start, start + blocks);
  start[blocks] = c.n;
  Index* perm = c.perm.data();
  Index* lu_start = c.lu_start.data();
  lu_start[0] = 0;
  Index largest = 0;
  for (Index k = 0; k < blocks; ++k) {
    const Index size = start[k + 1] - start[k];
    sort_ascending(perm + start[k], perm + start[k + 1]);
    for (Index p = start[k]; p < start[k + 1]; ++p) {
      at(c.position, perm[p]) = p;
      at(c.block_of, perm[p]) = k;
    }
    lu_start[k + 1] = lu_start[k] + size * size;
    largest = std::max(largest, size);
  }
  c.stats.blocks = static_cast<int>(blocks);
  c.stats.largest_block = static_cast<int>(largest);
}

// ---- 3./4. Gather the blocks and the off-diagonal entries -------------------

/// Where each nonzero entry goes, columns in permuted order: an entry of the
/// column's own block to its place in that block's contiguous column-major
/// workspace (lu_source, lu_target), any other entry (its row is then in a
/// later block: the order is topological) counted for its permuted row of the
/// off-diagonal CSR; then the off-diagonal entries are placed in a second
/// pass, so that each row's columns ascend. Depends on the pattern only.
void place_entries(Content& c) {
  const Index n = c.n;
  const Index* perm = c.perm.data();
  const Index* position = c.position.data();
  const Index* block_of = c.block_of.data();
  const Index* block_start = c.block_start.data();
  const Index* lu_start = c.lu_start.data();
  const Index* pattern_start = c.pattern_start.data();
  const Index* rows = c.pattern_rows.data();
  Index* lu_source = c.lu_source.data();
  Index* lu_target = c.lu_target.data();
  Index* row_start = c.offdiag_start.data();
  std::fill(row_start, row_start + n + 1, Index{0});
  Index entries = 0;
  for (Index q = 0; q < n; ++q) {
    const Index j = perm[q];
    const Index k = block_of[j];
    const Index first = block_start[k];
    const Index size = block_start[k + 1] - first;
    const Index target = lu_start[k] + (q - first) * size - first;
    for (Index e = pattern_start[j]; e < pattern_start[j + 1]; ++e) {
      const Index i = rows[e];
      if (block_of[i] == k) {
        lu_source[entries] = j * n + i;
        lu_target[entries] = target + position[i];
        ++entries;
      } else {
        ++row_start[position[i] + 1];
      }
    }
  }
  c.lu_entries = entries;
  for (Index p = 0; p < n; ++p) row_start[p + 1] += row_start[p];
  c.offdiag_entries = row_start[n];
  Index* fill = c.offdiag_fill.data();
  std::copy(row_start, row_start + n, fill);
  Index* column = c.offdiag_column.data();
  Index* source = c.offdiag_source.data();
  for (Index q = 0; q < n; ++q) {
    const Index j = perm[q];
    for (Index e = pattern_start[j]; e < pattern_start[j + 1]; ++e) {
      const Index i = rows[e];
      if (block_of[i] != block_of[j]) {
        const Index slot = fill[position[i]]++;
        column[slot] = q;
        source[slot] = j * n + i;
      }
    }
  }
}

/// The values of a in their places: each block's workspace zero, then its
/// entries, and the off-diagonal values.
void gather(Content& c, const double* a) {
  const Index* block_start = c.block_start.data();
  const Index* lu_start = c.lu_start.data();
  double* lu = c.lu.data();
  for (Index k = 0; k < c.blocks; ++k) {
    const Index size = block_start[k + 1] - block_start[k];
    // Column by column, not the whole workspace at once: a fill of the whole
    // (10 kB for a block of 35) becomes memset's `rep stosb`, slow to start
    // for a fill this short.
    for (double* target = lu + lu_start[k]; target < lu + lu_start[k + 1]; target += size) {
      std::fill(target, target + size, 0.0);
    }
  }
  const Index* lu_source = c.lu_source.data();
  const Index* lu_target = c.lu_target.data();
  for (Index e = 0; e < c.lu_entries; ++e) lu[lu_target[e]] = a[lu_source[e]];
  const Index* source = c.offdiag_source.data();
  double* value = c.offdiag_value.data();
  for (Index s = 0; s < c.offdiag_entries; ++s) value[s] = a[source[s]];
}

// ---- LU with row partial pivoting (Golub & Van Loan alg. 3.4.1) -------------

/// The first row of [k, size) with the largest |a| in column k (a NaN is never
/// larger, as in SUNDIALS' denseGETRF).
Index pivot_row(const double* column, Index k, Index size) {
  Index best = k;
  double largest = std::abs(column[k]);
  for (Index i = k + 1; i < size; ++i) {
    if (std::abs(column[i]) > largest) {
      largest = std::abs(column[i]);
      best = i;
    }
  }
  return best;
}

/// y[0, length) -= factor * x[0, length): contiguous, vectorised at -O3
/// (__restrict: the columns never overlap, so no run-time overlap test).
void subtract_scaled(double* __restrict y, const double* __restrict x, double factor, Index length) {
  for (Index i = 0; i < length; ++i) y[i] -= x[i] * factor;
}

/// The same for two columns y and z at once: they share the loads of x.
void subtract_scaled_2(double* __restrict y, double y_factor, double* __restrict z, double z_factor,
                       const double* __restrict x, Index length) {
  for (Index i = 0; i < length; ++i) {
    y[i] -= x[i] * y_factor;
    z[i] -= x[i] * z_factor;
  }
}

/// The same for four columns: they share the loads of x.
void subtract_scaled_4_columns(double* __restrict y0, double f0, double* __restrict y1, double f1,
                               double* __restrict y2, double f2, double* __restrict y3, double f3,
                               const double* __restrict x, Index length) {
  for (Index i = 0; i < length; ++i) {
    y0[i] -= x[i] * f0;
    y1[i] -= x[i] * f1;
    y2[i] -= x[i] * f2;
    y3[i] -= x[i] * f3;
  }
}

/// The rank-1 update of step k: columns j > k less l_k u_kj, four columns at
/// a time (then two, then one). A zero u_kj changes nothing (x - l * 0 = x
/// for a finite multiplier l) and is skipped: the big block stays sparse in
/// part, fill-in notwithstanding. Each column's update is its own: grouping
/// the columns changes no operation.
void update_trailing(double* a, Index size, Index k) {
  const double* l = a + k * size + k + 1;
  const Index length = size - k - 1;
  double* y[4];
  double u[4];
  int pending = 0;
  for (Index j = k + 1; j < size; ++j) {
    double* column = a + j * size;
    if (column[k] == 0.0) continue;
    y[pending] = column + k + 1;
    u[pending] = column[k];
    if (++pending == 4) {
      subtract_scaled_4_columns(y[0], u[0], y[1], u[1], y[2], u[2], y[3], u[3], l, length);
      pending = 0;
    }
  }
  if (pending == 3) {
    subtract_scaled_2(y[0], u[0], y[1], u[1], l, length);
    subtract_scaled(y[2], l, u[2], length);
  } else if (pending == 2) {
    subtract_scaled_2(y[0], u[0], y[1], u[1], l, length);
  } else if (pending == 1) {
    subtract_scaled(y[0], l, u[0], length);
  }
}

/// Factors the column-major size x size block a in place (L unit lower below
/// the diagonal, U on and above it), pivots[k] the row swapped with row k.
/// Returns -1, or the first column k whose pivot is exactly zero (the
/// factorisation stops there, as SUNDIALS' denseGETRF does).
Index factor_block(double* a, Index size, Index* pivots) {
  for (Index k = 0; k < size; ++k) {
    double* column_k = a + k * size;
    const Index p = pivot_row(column_k, k, size);
    pivots[k] = p;
    if (column_k[p] == 0.0) return k;
    if (p != k) {
      for (Index j = 0; j < size; ++j) std::swap(a[j * size + k], a[j * size + p]);
    }
    const double pivot = column_k[k];
    for (Index i = k + 1; i < size; ++i) column_k[i] /= pivot;
    update_trailing(a, size, k);
  }
  return -1;
}

/// y[0, length) = (y - x * x_factor) - w * w_factor: two steps of
/// subtract_scaled on one y, in that order, each y[i] rounded as by the two
/// calls, with one pass over y.
void subtract_scaled_twice(double* __restrict y, const double* __restrict x, double x_factor,
                           const double* __restrict w, double w_factor, Index length) {
  for (Index i = 0; i < length; ++i) y[i] = (y[i] - x[i] * x_factor) - w[i] * w_factor;
}

/// y[0, length) = (((y - x0 f0) - x1 f1) - x2 f2) - x3 f3: four steps of
/// subtract_scaled on one y, in that order, with one pass over y.
void subtract_scaled_4(double* __restrict y, const double* __restrict x0, double f0,
                       const double* __restrict x1, double f1, const double* __restrict x2, double f2,
                       const double* __restrict x3, double f3, Index length) {
  for (Index i = 0; i < length; ++i) y[i] = (((y[i] - x0[i] * f0) - x1[i] * f1) - x2[i] * f2) - x3[i] * f3;
}

/// r = (LU)^-1 r for one factored block whose row swaps r has had already
/// (rhs_row): the unit lower and the upper triangular solves by columns
/// (denseGETRS' order), four (then two, then one) columns a pass: each entry
/// of r sees the same operations in the same order as with one column a pass.
void solve_block(const double* lu, Index size, double* r) {
  // Forward, columns k .. k + 3: first the entries k + 1 .. k + 3 (the small
  // triangle, each less its terms in column order), then those below.
  Index k = 0;
  for (; k + 4 < size; k += 4) {
    const double* l0 = lu + k * size;
    const double* l1 = l0 + size;
    const double* l2 = l1 + size;
    const double* l3 = l2 + size;
    r[k + 1] -= l0[k + 1] * r[k];
    r[k + 2] = (r[k + 2] - l0[k + 2] * r[k]) - l1[k + 2] * r[k + 1];
    r[k + 3] = ((r[k + 3] - l0[k + 3] * r[k]) - l1[k + 3] * r[k + 1]) - l2[k + 3] * r[k + 2];
    subtract_scaled_4(r + k + 4, l0 + k + 4, r[k], l1 + k + 4, r[k + 1], l2 + k + 4, r[k + 2], l3 + k + 4,
                      r[k + 3], size - k - 4);
  }
  for (; k + 2 < size; k += 2) {
    const double* l0 = lu + k * size;
    const double* l1 = l0 + size;
    r[k + 1] -= l0[k + 1] * r[k];
    subtract_scaled_twice(r + k + 2, l0 + k + 2, r[k], l1 + k + 2, r[k + 1], size - k - 2);
  }
  if (k + 1 < size) subtract_scaled(r + k + 1, lu + k * size + k + 1, r[k], size - k - 1);
  // Backward, columns k .. k - 3 from the last: the same grouping.
  for (k = size - 1; k >= 3; k -= 4) {
    const double* u3 = lu + k * size;
    const double* u2 = u3 - size;
    const double* u1 = u2 - size;
    const double* u0 = u1 - size;
    r[k] /= u3[k];
    r[k - 1] -= u3[k - 1] * r[k];
    r[k - 1] /= u2[k - 1];
    r[k - 2] = (r[k - 2] - u3[k - 2] * r[k]) - u2[k - 2] * r[k - 1];
    r[k - 2] /= u1[k - 2];
    r[k - 3] = ((r[k - 3] - u3[k - 3] * r[k]) - u2[k - 3] * r[k - 1]) - u1[k - 3] * r[k - 2];
    r[k - 3] /= u0[k - 3];
    subtract_scaled_4(r, u3, r[k], u2, r[k - 1], u1, r[k - 2], u0, r[k - 3], k - 3);
  }
  for (; k >= 1; k -= 2) {
    const double* u1 = lu + k * size;
    const double* u0 = u1 - size;
    r[k] /= u1[k];
    r[k - 1] -= u1[k - 1] * r[k];
    r[k - 1] /= u0[k - 1];
    subtract_scaled_twice(r, u1, r[k], u0, r[k - 1], k - 1);
  }
  if (k == 0) r[0] /= lu[0];
}

/// factor_block of a 2 x 2 block, its operations in their order: the pivot
/// (the second row only if strictly larger), the swap, the multiplier, the
/// update unless u_01 is zero, the second pivot.
Index factor_pair(double* a, Index* pivots) {
  const Index p = std::abs(a[1]) > std::abs(a[0]) ? 1 : 0;
  pivots[0] = p;
  if (a[p] == 0.0) return 0;
  if (p != 0) {
    std::swap(a[0], a[1]);
    std::swap(a[2], a[3]);
  }
  a[1] /= a[0];
  if (a[2] != 0.0) a[3] -= a[1] * a[2];
  pivots[1] = 1;
  return a[3] == 0.0 ? 1 : -1;
}

/// Factors every block in solve order, and records each block's row swaps
/// as rhs_row; false (and last_flag) at the first exact zero pivot.
bool factor_blocks(Content& c) {
  for (Index k = 0; k < c.blocks; ++k) {
    const Index first = at(c.block_start, k);
    const Index size = at(c.block_start, k + 1) - first;
    double* a = c.lu.data() + at(c.lu_start, k);
    Index* pivots = c.pivots.data() + first;
    Index zero = -1;
    if (size == 1) {  // factor_block of a singleton: no multiplier, no update
      pivots[0] = 0;
      if (a[0] == 0.0) zero = 0;
    } else if (size == 2) {
      zero = factor_pair(a, pivots);
    } else {
      zero = factor_block(a, size, pivots);
    }
    if (zero >= 0) {
      c.last_flag = at(c.perm, first + zero) + 1;
      return false;
    }
    Index* rows = c.rhs_row.data() + first;
    for (Index i = 0; i < size; ++i) rows[i] = first + i;
    for (Index i = 0; i < size; ++i) std::swap(rows[i], rows[pivots[i]]);
  }
  return true;
}

// ---- SUNLinearSolver operations ---------------------------------------------

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content* c = content_of(s);
  c->factored = false;
  if (SUNMatGetID(a) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(a) != c->n ||
      SUNDenseMatrix_Columns(a) != c->n) {
    c->last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const double* data = SUNDenseMatrix_Data(a);
  ++c->stats.setups;
  if (update_mask(*c, data)) {  // a new pattern: analyse it (else the last analysis holds)
    read_pattern(*c);
    c->stats.nonzeros = static_cast<int>(at(c->pattern_start, c->n));
    find_components(*c);
    order_blocks(*c);
    place_entries(*c);
    c->analysed = true;
    ++c->stats.analyses;
  }
  gather(*c, data);
  if (!factor_blocks(*c)) return SUNLS_LUFACT_FAIL;  // recoverable, as SUNLinSol_Dense
  c->factored = true;
  c->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

/// Block forward substitution: each block's right-hand side less its
/// off-diagonal products with the earlier blocks' solution, then its LU solve.
int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content* c = content_of(s);
  if (!c->factored) {  // no setup, or the last one failed: no factors to use
    c->last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const Index n = c->n;
  const Index* perm = c->perm.data();
  double* r = c->work.data();
  // b is read, block by block, before x is written at the end: x and b may alias.
  const double* b_data = N_VGetArrayPointer(b);
  const Index* row_start = c->offdiag_start.data();
  const Index* column = c->offdiag_column.data();
  const double* value = c->offdiag_value.data();
  const Index* block_start = c->block_start.data();
  const Index* lu_start = c->lu_start.data();
  const double* lu = c->lu.data();
  const Index* rhs_row = c->rhs_row.data();
  for (Index k = 0; k < c->blocks; ++k) {
    const Index first = block_start[k];
    const Index last = block_start[k + 1];
    for (Index p = first; p < last; ++p) {
      const Index row = rhs_row[p];  // the block's row swaps, applied as r is read
      double sum = b_data[perm[row]];
      for (Index e = row_start[row]; e < row_start[row + 1]; ++e) sum -= value[e] * r[column[e]];
      r[p] = sum;
    }
    const double* block_lu = lu + lu_start[k];
    double* block_r = r + first;
    if (last - first == 1) {  // solve_block of a singleton: one division
      block_r[0] /= block_lu[0];
    } else if (last - first == 2) {  // solve_block of a pair, its operations in their order
      block_r[1] -= block_lu[1] * block_r[0];
      block_r[1] /= block_lu[3];
      block_r[0] -= block_lu[2] * block_r[1];
      block_r[0] /= block_lu[0];
    } else {
      solve_block(block_lu, last - first, block_r);
    }
  }
  double* x_data = N_VGetArrayPointer(x);
  for (Index p = 0; p < n; ++p) x_data[perm[p]] = r[p];
  c->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}


/// The words of every buffer, as allocated (an Index is one integer word).
int space(SUNLinearSolver s, long* real_words, long* integer_words) {
  const Content* c = content_of(s);
  const std::size_t reals = c->lu.size() + c->offdiag_value.size() + c->work.size();
  std::size_t integers = 0;
  for (const std::vector<Index>* v :
       {&c->pattern_start, &c->pattern_rows, &c->dfs_index, &c->lowlink, &c->tarjan_stack,
        &c->call_vertex, &c->call_edge, &c->perm, &c->position, &c->block_of, &c->block_start,
        &c->lu_start, &c->lu_source, &c->lu_target, &c->pivots, &c->rhs_row, &c->offdiag_start, &c->offdiag_fill,
        &c->offdiag_column, &c->offdiag_source}) {
    integers += v->size();
  }
  integers += c->mask.size();  // 64-bit words, as an Index
  *real_words = static_cast<long>(reals);
  *integer_words = static_cast<long>(integers);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_block_triangular_linear_solver(sunindextype n, SUNContext context) {
  // n^2 entries must be countable (the pattern and the LU workspace hold n^2).
  if (n <= 0 || n > std::numeric_limits<Index>::max() / n) return nullptr;
  // std::bad_alloc or std::length_error for a size too large: nullptr.
  return direct_linear_solver::make<Content>(context, setup, solve, space, n);
}

BlockTriangularStats block_triangular_stats(SUNLinearSolver s) {
  assert(s != nullptr && s->ops->setup == setup);  // made by make_block_triangular_linear_solver
  return content_of(s)->stats;
}

}  // namespace rlvsim
