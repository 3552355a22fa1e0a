#pragma once
// Random tables and query coordinates for the tests that compare table
// look-up paths bit for bit (table_located_test, table_slice_test).

#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "model/table.h"

namespace rlvsim::test {

/// Which axes of a random table interpolate cubically (each with chance 1/2).
enum class RandomCubicAxes {
  kNone,
  kThreeOrMoreBreakpoints,  ///< a true cubic: the table is not all-linear
  kTwoBreakpoints,          ///< a cubic of two breakpoints is the linear blend (table.h): still all-linear
};

/// A table of `dims` axes of 1-7 breakpoints (1 with chance 0.15), clamped or
/// extrapolated, values in [-3, 3], each set to exactly 0 with chance
/// zero_share (a signed-zero slip in a blend shows there).
inline Table random_table(std::mt19937_64& rng, std::size_t dims, RandomCubicAxes cubic, double zero_share = 0.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TableAxis> axes;
  std::size_t count = 1;
  for (std::size_t d = 0; d < dims; ++d) {
    const std::size_t n = u(rng) < 0.15 ? 1 : 2 + static_cast<std::size_t>(u(rng) * 6.0);
    std::vector<double> b;
    double x = -2.0 + 2.0 * u(rng);
    for (std::size_t i = 0; i < n; ++i) {
      b.push_back(x);
      x += 0.1 + u(rng);
    }
    EdgePolicy edge = EdgePolicy::kClamp;
    if (n > 1) edge = u(rng) < 0.5 ? EdgePolicy::kClamp : EdgePolicy::kExtrapolate;
    const bool may_be_cubic = (cubic == RandomCubicAxes::kThreeOrMoreBreakpoints && n >= 3) ||
                              (cubic == RandomCubicAxes::kTwoBreakpoints && n == 2);
    const TableInterpolation interp =
        may_be_cubic && u(rng) < 0.5 ? TableInterpolation::kCubic : TableInterpolation::kLinear;
    axes.push_back(TableAxis{"x" + std::to_string(d), b, edge, interp});
    count *= n;
  }
  std::vector<double> values(count);
  for (double& v : values) v = -3.0 + 6.0 * u(rng);
  if (zero_share > 0.0) {
    for (double& v : values) {
      if (u(rng) < zero_share) v = 0.0;
    }
  }
  return Table("random", axes, values);
}

/// A query on one axis of breakpoints b: at a breakpoint, beyond an end,
/// inside, or (with chance nan_share) NaN.
inline double random_coordinate(std::mt19937_64& rng, const std::vector<double>& b, double nan_share = 0.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (r < nan_share) return std::nan("");
  if (r < 0.3) return b[static_cast<std::size_t>(u(rng) * static_cast<double>(b.size()))];
  if (r < 0.4) return b.front() - 0.5 * u(rng);
  if (r < 0.5) return b.back() + 0.5 * u(rng);
  return b.front() + (b.back() - b.front()) * u(rng);
}

}  // namespace rlvsim::test
