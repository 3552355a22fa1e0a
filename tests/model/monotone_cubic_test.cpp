// MonotoneCubic against its defining properties (Fritsch & Carlson 1980):
// interpolation at the knots, exactness for linear data, monotonicity between
// monotone knots, C1 continuity, held end values.
#include "model/monotone_cubic.h"

#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>

using rlvsim::MonotoneCubic;

TEST_CASE("monotone cubic: passes through the knots and reproduces a straight line") {
  const MonotoneCubic f({0.0, 1.0, 3.0, 4.0}, {2.0, 4.0, 8.0, 10.0});  // y = 2x + 2
  CHECK(f(0.0) == 2.0);
  CHECK(f(3.0) == 8.0);
  for (double x = 0.0; x <= 4.0; x += 0.125) CHECK(f(x) == doctest::Approx(2.0 * x + 2.0).epsilon(1e-14));
  CHECK(f(-1.0) == 2.0);  // held beyond the ends
  CHECK(f(9.0) == 10.0);
}

TEST_CASE("monotone cubic: no overshoot on monotone data with a sharp step (where a spline rings)") {
  const MonotoneCubic f({0, 10, 20, 30, 40}, {90, 89, 60, 59, 58});
  double previous = f(0.0);
  for (double x = 0.05; x <= 40.0; x += 0.05) {
    const double v = f(x);
    CHECK(v <= previous + 1e-12);  // non-increasing everywhere
    CHECK(v >= 58.0 - 1e-12);
    previous = v;
  }
}

TEST_CASE("monotone cubic: C1 at an interior knot (one-sided difference quotients agree)") {
  const MonotoneCubic f({0, 1, 2, 4}, {0, 1, 4, 5});
  const double h = 1e-6;
  const double left = (f(2.0) - f(2.0 - h)) / h, right = (f(2.0 + h) - f(2.0)) / h;
  CHECK(left == doctest::Approx(right).epsilon(1e-4));
  // A local extremum in the data gets a zero slope there.
  const MonotoneCubic g({0, 1, 2}, {0, 1, 0});
  CHECK((g(1.0 + h) - g(1.0 - h)) / (2 * h) == doctest::Approx(0.0).epsilon(1e-6));
}

TEST_CASE("monotone cubic: rejects bad knots") {
  CHECK_THROWS_AS(MonotoneCubic({0.0}, {1.0}), std::invalid_argument);
  CHECK_THROWS_AS(MonotoneCubic({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  CHECK_THROWS_AS(MonotoneCubic({0.0, 1.0}, {1.0, NAN}), std::invalid_argument);
}
