#include "model/monotone_cubic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rlvsim {

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("monotone cubic: need at least two points, x and y of equal size");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) throw std::invalid_argument("monotone cubic: non-finite point");
    if (i > 0 && !(x_[i] > x_[i - 1])) throw std::invalid_argument("monotone cubic: x must increase strictly");
  }
  std::vector<double> secant(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) secant[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  slope_.assign(n, 0.0);
  slope_.front() = secant.front();
  slope_.back() = secant.back();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double a = secant[i - 1], b = secant[i];
    slope_[i] = (a * b > 0.0) ? 2.0 * a * b / (a + b) : 0.0;  // harmonic mean (Fritsch-Butland form)
  }
  // End slopes: limited to three times the secant so the end pieces stay monotone.
  for (std::size_t e : {std::size_t{0}, n - 1}) {
    const double s = secant[e == 0 ? 0 : n - 2];
    if (slope_[e] * s <= 0.0) slope_[e] = 0.0;
    if (std::abs(slope_[e]) > 3.0 * std::abs(s)) slope_[e] = 3.0 * s;
  }
}

double MonotoneCubic::operator()(double x) const {
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i];
  const double t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * slope_[i] + (-2 * t3 + 3 * t2) * y_[i + 1] +
         (t3 - t2) * h * slope_[i + 1];
}

}  // namespace rlvsim
