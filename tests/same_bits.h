#pragma once
// Bit-for-bit comparisons for tests that assert a faster path gives exactly
// the values of the plain one.

#include <cmath>
#include <cstring>

namespace rlvsim::test {

/// Identical bit patterns (+0 and -0 differ; a NaN equals only the same NaN).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Identical bit patterns, or both NaN: the payload of a NaN that two
/// operations produce in a different order is not specified.
inline bool same_bits_or_both_nan(double a, double b) { return (std::isnan(a) && std::isnan(b)) || same_bits(a, b); }

}  // namespace rlvsim::test
