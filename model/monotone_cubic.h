#pragma once
// MonotoneCubic: piecewise-cubic Hermite interpolation through (x_i, y_i) with
// Fritsch-Carlson slopes (F. N. Fritsch, R. E. Carlson, "Monotone Piecewise
// Cubic Interpolation", SIAM J. Numer. Anal. 17(2), 1980): C1, and monotone on
// every interval where the data are monotone (no overshoot between knots).
// Slopes: the harmonic mean of the adjacent secants where they have the same
// sign, 0 where they differ or one is 0; one-sided secants at the ends. Beyond
// the first and last knot the end values are held.
// Used for the steering profiles of the trajectory optimiser
// (sim/reference/ascent_optimizer.h): a smooth pitch programme through a few knots.

#include <vector>

namespace rlvsim {

class MonotoneCubic {
 public:
  /// x strictly increasing, at least two points, all finite; throws std::invalid_argument otherwise.
  MonotoneCubic(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;

 private:
  std::vector<double> x_, y_, slope_;
};

}  // namespace rlvsim
