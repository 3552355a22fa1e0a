// Validates TableSlice and Table::last_axis_slice (a table with its last axis
// held at one coordinate) and the layout key of Table::at_same_axes. Both are
// faster routes to numbers the table already gives, so the truth is the
// table's own located lookup (tests/model/table_located_test.cpp checks that
// against the plain one), bit for bit: the slice must do the same
// floating-point operations in the same order. No tolerance (NaN == NaN).
//
// Random all-linear tables of 1 to 4 axes (some with one breakpoint, clamp
// and extrapolate, linear and 2-breakpoint "cubic" axes, which are linear),
// held inside a cell, exactly at breakpoints (where the one-sided slopes
// differ), at and beyond the ends; the other axes queried the same way and
// with NaN.

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "model/table.h"

namespace rlvsim {
namespace {

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

Table random_linear_table(std::mt19937_64& rng, std::size_t dims) {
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
    // A cubic axis of two breakpoints is the linear blend (table.h): still all-linear.
    const TableInterpolation interp = n == 2 && u(rng) < 0.5 ? TableInterpolation::kCubic : TableInterpolation::kLinear;
    axes.push_back(TableAxis{"x" + std::to_string(d), b, edge, interp});
    count *= n;
  }
  std::vector<double> values(count);
  for (double& v : values) v = -3.0 + 6.0 * u(rng);
  // Some exact zeros: a signed-zero slip in the blend would show there.
  for (double& v : values) {
    if (u(rng) < 0.1) v = 0.0;
  }
  return Table("random", axes, values);
}

/// A query on one axis: inside a cell, at a breakpoint, beyond an end, or (nan_share) NaN.
double random_coordinate(std::mt19937_64& rng, const std::vector<double>& b, double nan_share) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (r < nan_share) return std::nan("");
  if (r < 0.3) return b[static_cast<std::size_t>(u(rng) * static_cast<double>(b.size()))];
  if (r < 0.4) return b.front() - 0.5 * u(rng);
  if (r < 0.5) return b.back() + 0.5 * u(rng);
  return b.front() + (b.back() - b.front()) * u(rng);
}

}  // namespace

TEST_CASE("a slice's value and slopes equal the full table's located ones bit for bit") {
  std::mt19937_64 rng(20261213);
  int checked = 0;
  for (std::size_t dims = 1; dims <= 4; ++dims) {
    for (int k = 0; k < 60; ++k) {
      const Table t = random_linear_table(rng, dims);
      const std::size_t last = dims - 1;
      for (int h = 0; h < 6; ++h) {
        const double x_last = random_coordinate(rng, t.axis(last).breakpoints, 0.0);
        const TableSlice slice(t, x_last);
        CHECK(slice.x_last() == x_last);
        CHECK(slice.values().dimensions() == dims - 1);
        for (int q = 0; q < 15; ++q) {
          std::vector<AxisLocation> where;
          for (std::size_t d = 0; d < last; ++d) where.push_back(t.locate(d, random_coordinate(rng, t.axis(d).breakpoints, 0.05)));
          std::vector<AxisLocation> full = where;
          full.push_back(t.locate(last, x_last));
          INFO("dims " << dims << " x_last " << x_last);
          CHECK(same_bits(slice.at(where), t.at(full)));
          CHECK(same_bits(slice.right_slope(where), t.right_slope(full, last)));
          CHECK(same_bits(slice.central_slope(where), t.central_slope(full, last)));
          ++checked;
        }
      }
    }
  }
  CHECK(checked == 4 * 60 * 6 * 15);
}

TEST_CASE("last_axis_slice at a slope face gives the blend at t = 0 and t = 1 of that cell") {
  // 2 x 3 table, last axis {0, 1, 3}: the face t = 1 of cell 1 is the column at 3.
  const Table t("t", {TableAxis{"a", {0.0, 1.0}}, TableAxis{"b", {0.0, 1.0, 3.0}}}, {1.0, 2.0, 4.0, -1.0, 0.5, 7.0});
  AxisLocation face;
  face.cell = 1;
  face.t = 1.0;
  const Table upper = t.last_axis_slice(face);
  REQUIRE(upper.dimensions() == 1);
  CHECK(upper.values() == std::vector<double>{4.0, 7.0});
  CHECK(upper.axis(0).breakpoints == t.axis(0).breakpoints);
  face.t = 0.0;
  CHECK(t.last_axis_slice(face).values() == std::vector<double>{2.0, 0.5});
}

TEST_CASE("a slice needs an all-linear table with an axis and a coordinate it can locate") {
  const Table cubic("cubic", {TableAxis{"a", {0.0, 1.0, 2.0}, EdgePolicy::kClamp, TableInterpolation::kCubic}},
                    {0.0, 1.0, 4.0});
  CHECK_THROWS_AS(TableSlice(cubic, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(TableSlice(Table::constant(1.0), 0.0), std::invalid_argument);
  const Table strict("strict", {TableAxis{"a", {0.0, 1.0}, EdgePolicy::kError}}, {0.0, 1.0});
  CHECK_THROWS_AS(TableSlice(strict, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(TableSlice(strict, 1.5), std::out_of_range);
  // A 1-D table's slice is the 0-D table of its value there.
  const TableSlice s(strict, 0.25);
  CHECK(s.values().dimensions() == 0);
  CHECK(same_bits(s.at({}), strict.at(0.25)));
  CHECK(same_bits(s.central_slope({}), 1.0));  // (1 - 0) / (1 - 0) inside the cell
}

TEST_CASE("at_same_axes tells layouts apart by the breakpoint counts, also beyond the packed key") {
  // Same number of axes and of values (2 x 3 and 3 x 2): different layouts,
  // looked up one by one; and a 1-D table of 2^15 breakpoints, whose layout
  // does not fit the packed key (15 bits a count), compared in full.
  const Table a("a", {TableAxis{"x", {0.0, 1.0}}, TableAxis{"y", {0.0, 1.0, 2.0}}}, {0.0, 1.0, 2.0, 3.0, 4.0, 5.0});
  const Table b("b", {TableAxis{"x", {0.0, 1.0, 2.0}}, TableAxis{"y", {0.0, 1.0}}}, {5.0, 4.0, 3.0, 2.0, 1.0, 0.0});
  const std::array<AxisLocation, 2> where{a.locate(0, 0.3), a.locate(1, 1.6)};
  const std::array<const Table*, 2> pair{&a, &b};
  std::array<double, 2> out{};
  Table::at_same_axes(pair, where, out);
  CHECK(same_bits(out[0], a.at(where)));
  CHECK(same_bits(out[1], b.at(where)));

  const std::size_t n = std::size_t{1} << 15;
  std::vector<double> bp(n), v1(n), v2(n);
  for (std::size_t i = 0; i < n; ++i) {
    bp[i] = static_cast<double>(i);
    v1[i] = std::sin(0.01 * static_cast<double>(i));
    v2[i] = std::cos(0.01 * static_cast<double>(i));
  }
  const Table long1("long1", {TableAxis{"x", bp}}, v1), long2("long2", {TableAxis{"x", bp}}, v2);
  const std::array<AxisLocation, 1> at{long1.locate(0, 12345.6)};
  const std::array<const Table*, 2> longs{&long1, &long2};
  Table::at_same_axes(longs, at, out);
  CHECK(same_bits(out[0], long1.at(12345.6)));
  CHECK(same_bits(out[1], long2.at(12345.6)));
}

}  // namespace rlvsim
