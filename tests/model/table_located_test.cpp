// Validates Table's located lookups (Table::locate, at / right_slope /
// central_slope from AxisLocations): they are a faster route to the same
// numbers, so the truth is the plain lookup itself, bit for bit (the located
// path must do the same floating-point operations in the same order).
//
// Random tables of 1 to 4 axes (some with one breakpoint, edge policies
// clamp, extrapolate and error, linear and cubic axes), queried inside cells,
// exactly at breakpoints (where one-sided slopes differ), at and beyond the
// ends, and with NaN. No tolerance: the comparisons are exact (NaN == NaN).

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "model/table.h"
#include "tests/model/random_table.h"
#include "tests/same_bits.h"

namespace rlvsim {
namespace {

using test::random_coordinate;
using test::RandomCubicAxes;
using test::same_bits_or_both_nan;

/// A random table and its breakpoints (test::random_table).
struct RandomTable {
  Table table;
  std::vector<std::vector<double>> breakpoints;
};

RandomTable random_table(std::mt19937_64& rng, std::size_t dims, bool allow_cubic) {
  Table t = test::random_table(rng, dims, allow_cubic ? RandomCubicAxes::kThreeOrMoreBreakpoints : RandomCubicAxes::kNone);
  std::vector<std::vector<double>> breakpoints;
  for (const TableAxis& axis : t.axes()) breakpoints.push_back(axis.breakpoints);
  return {std::move(t), std::move(breakpoints)};
}

void check_same(const Table& t, const std::vector<double>& x) {
  std::vector<AxisLocation> where;
  for (std::size_t d = 0; d < x.size(); ++d) where.push_back(t.locate(d, x[d]));
  const double plain = t(x), located = t.at(where);
  INFO("plain " << plain << " located " << located);
  CHECK(same_bits_or_both_nan(plain, located));
  for (std::size_t axis = 0; axis < x.size(); ++axis) {
    const double r = t.right_slope(x, axis), rl = t.right_slope(where, axis);
    const double c = t.central_slope(x, axis), cl = t.central_slope(where, axis);
    INFO("axis " << axis << ": right " << r << " vs " << rl << ", central " << c << " vs " << cl);
    CHECK(same_bits_or_both_nan(r, rl));
    CHECK(same_bits_or_both_nan(c, cl));
  }
}

}  // namespace

TEST_CASE("located lookups and slopes equal the plain ones bit for bit on random linear tables") {
  std::mt19937_64 rng(20261213);
  for (std::size_t dims = 1; dims <= 4; ++dims) {
    for (int k = 0; k < 60; ++k) {
      const RandomTable r = random_table(rng, dims, false);
      for (int q = 0; q < 40; ++q) {
        std::vector<double> x;
        for (const auto& b : r.breakpoints) x.push_back(random_coordinate(rng, b));
        check_same(r.table, x);
      }
    }
  }
}

TEST_CASE("with a cubic axis the located lookup is the full lookup, with the same numbers") {
  std::mt19937_64 rng(7);
  for (std::size_t dims = 1; dims <= 3; ++dims) {
    for (int k = 0; k < 30; ++k) {
      const RandomTable r = random_table(rng, dims, true);
      for (int q = 0; q < 20; ++q) {
        std::vector<double> x;
        for (const auto& b : r.breakpoints) x.push_back(random_coordinate(rng, b));
        check_same(r.table, x);
      }
    }
  }
}

TEST_CASE("a NaN query is NaN through a location; under edge policy error locate throws as a lookup does") {
  const Table t("t", {TableAxis{"a", {0.0, 1.0, 2.0}, EdgePolicy::kClamp}, TableAxis{"b", {0.0, 1.0}, EdgePolicy::kError}},
                {0.0, 1.0, 2.0, 3.0, 4.0, 5.0});
  const std::array<AxisLocation, 2> where{t.locate(0, std::nan("")), t.locate(1, 0.5)};
  CHECK(std::isnan(t.at(where)));
  CHECK(std::isnan(t.right_slope(where, 0)));
  CHECK_THROWS_AS(t.locate(1, 1.5), std::out_of_range);
  CHECK_THROWS_AS(t.locate(2, 0.0), std::invalid_argument);
  const std::array<AxisLocation, 1> too_few{t.locate(0, 0.5)};
  CHECK_THROWS_AS(t.at(too_few), std::invalid_argument);
  CHECK_THROWS_AS(t.central_slope(where, 2), std::invalid_argument);
}

TEST_CASE("a location on one table serves another with the same axis, and same_axis tells which") {
  const TableAxis mach{"mach", {0.5, 1.0, 2.0, 4.0}};
  const TableAxis alpha{"alpha_rad", {0.0, 0.2, 0.4}};
  const TableAxis other_alpha{"alpha_rad", {0.0, 0.25, 0.4}};
  std::vector<double> v1(12), v2(12);
  for (std::size_t i = 0; i < 12; ++i) {
    v1[i] = 0.1 * static_cast<double>(i * i);
    v2[i] = std::sin(static_cast<double>(i));
  }
  const Table a("CL", {mach, alpha}, v1), b("CD", {mach, alpha}, v2), c("Cm", {mach, other_alpha}, v2);
  CHECK(a.same_axis(0, b, 0));
  CHECK(a.same_axis(1, b, 1));
  CHECK(a.same_axis(0, c, 0));
  CHECK_FALSE(a.same_axis(1, c, 1));  // other breakpoints
  CHECK_FALSE(a.same_axis(0, b, 1));  // other name
  CHECK_FALSE(a.same_axis(2, b, 0));  // no such axis
  const std::array<AxisLocation, 2> where{a.locate(0, 1.7), a.locate(1, 0.31)};
  CHECK(same_bits_or_both_nan(b.at(where), b.at(1.7, 0.31)));
}

TEST_CASE("at_same_axes gives each table's located value bit for bit, and looks up unlike tables one by one") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t dims = 1; dims <= 4; ++dims) {
    for (int k = 0; k < 30; ++k) {
      const RandomTable r = random_table(rng, dims, false);
      std::vector<double> other(r.table.values().size());
      for (double& v : other) v = u(rng);
      const Table twin("twin", r.table.axes(), other);
      std::vector<TableAxis> cubic_axes = r.table.axes();
      for (TableAxis& a : cubic_axes) {
        if (a.breakpoints.size() >= 3) a.interpolation = TableInterpolation::kCubic;
      }
      const Table cubic_twin("cubic twin", cubic_axes, other);
      for (int q = 0; q < 20; ++q) {
        std::vector<double> x;
        for (const auto& b : r.breakpoints) x.push_back(random_coordinate(rng, b));
        std::vector<AxisLocation> where;
        for (std::size_t d = 0; d < x.size(); ++d) where.push_back(r.table.locate(d, x[d]));
        const std::array<const Table*, 2> pair{&r.table, &twin};
        std::array<double, 2> out{};
        Table::at_same_axes(pair, where, out);
        CHECK(same_bits_or_both_nan(out[0], r.table(x)));
        CHECK(same_bits_or_both_nan(out[1], twin(x)));
        // A table with a cubic axis in the list: looked up by itself, as its own lookup.
        const std::array<const Table*, 2> mixed{&r.table, &cubic_twin};
        Table::at_same_axes(mixed, where, out);
        CHECK(same_bits_or_both_nan(out[0], r.table(x)));
        CHECK(same_bits_or_both_nan(out[1], cubic_twin(x)));
      }
    }
  }
}

}  // namespace rlvsim
