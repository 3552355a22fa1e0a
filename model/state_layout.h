#pragma once
// StateLayout: the one place where the flat state vector is laid out, by name.
//
// Blocks are registered once (name, size, units, absolute tolerance) while a
// vehicle is being built; models then look their blocks up by name and keep
// the returned StateBlock handle. An unknown name fails at start-up, not
// mid-run (Basilisk's dynParamManager habit). Nothing else in the code
// hard-codes an index.
//
// Standard block names of the rigid-body core (declared in sim/core/rigid_body_blocks.h):
//   position_eci   [m]      3   r_eci
//   velocity_eci   [m/s]    3   v_eci (inertial velocity)
//   q_eci_to_body  [-]      4   scalar-first quaternion, body attitude w.r.t. ECI
//   omega_body     [rad/s]  3   body rate relative to ECI, body axes
//   mass           [kg]     1
// Later models add theirs (actuator position/rate pairs, sensor filters,
// a navigation quaternion) through the same add_block().

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rlvsim {

/// Handle of one named block: offset and size in the flat vector.
struct StateBlock {
  std::size_t offset = 0;
  std::size_t size = 0;

  /// Read-only view of this block inside a state vector.
  std::span<const double> of(std::span<const double> y) const { return y.subspan(offset, size); }
  std::span<double> of(std::span<double> y) const { return y.subspan(offset, size); }
  /// Fixed-size Eigen views (size checked in debug builds).
  template <int N>
  Eigen::Map<const Eigen::Matrix<double, N, 1>> vec(std::span<const double> y) const {
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(y.data() + offset);
  }
  template <int N>
  Eigen::Map<Eigen::Matrix<double, N, 1>> vec(std::span<double> y) const {
    return Eigen::Map<Eigen::Matrix<double, N, 1>>(y.data() + offset);
  }
  double scalar(std::span<const double> y) const { return y[offset]; }
  double& scalar(std::span<double> y) const { return y[offset]; }
};

/// Description of a block, for output, tolerances and diagnostics.
struct StateBlockInfo {
  std::string name;
  std::size_t offset = 0;
  std::size_t size = 0;
  std::string units;
  double absolute_tolerance = 0.0;  ///< [units] per component, for CVodeSVtolerances
};

class StateLayout {
 public:
  /// Registers a block; throws std::invalid_argument on a duplicate name,
  /// size 0 or a non-positive tolerance.
  StateBlock add_block(const std::string& name, std::size_t size, const std::string& units,
                       double absolute_tolerance);

  /// Looks a block up; throws std::out_of_range naming the block and the
  /// blocks that exist.
  StateBlock block(const std::string& name) const;
  bool has_block(const std::string& name) const;

  std::size_t size() const { return size_; }
  const std::vector<StateBlockInfo>& blocks() const { return blocks_; }

  /// Absolute tolerance of every component, in layout order.
  std::vector<double> absolute_tolerances() const;
  /// Sets the absolute tolerance of the blocks that `pattern` names: a block
  /// name, or a prefix followed by '*' ("actuator_*": every actuator block).
  /// Returns how many blocks it set; throws std::invalid_argument on a
  /// non-positive or non-finite tolerance.
  std::size_t set_absolute_tolerance(const std::string& pattern, double absolute_tolerance);
  /// Component names such as "position_eci[0]", in layout order.
  std::vector<std::string> component_names() const;
  /// Name of the block holding component i ("" if out of range).
  std::string block_of_component(std::size_t i) const;

  /// Describes the first non-finite component of y, e.g.
  /// "omega_body[2] is nan"; empty if every component is finite.
  std::string first_non_finite(std::span<const double> y) const;

 private:
  std::vector<StateBlockInfo> blocks_;
  std::size_t size_ = 0;
};

}  // namespace rlvsim
