#include "sim/reference/nesc_comparison.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "io/hdf5_reader.h"

namespace rlvsim {

namespace {
// Exact conversion factors (../shared/validation/nesc/README.md).
constexpr double kFoot_m = 0.3048;
constexpr double kDeg_per_rad = 180.0 / std::numbers::pi;
constexpr double kPoundForce_N = 4.4482216152605;
constexpr double kSlug_kg = 14.593902937206;
constexpr double kPsf_Pa = kPoundForce_N / (kFoot_m * kFoot_m);
constexpr double kSlugPerFt3_kg_m3 = kSlug_kg / (kFoot_m * kFoot_m * kFoot_m);
double wrap_degrees(double d) {
  d = std::remainder(d, 360.0);
  return d;
}
}  // namespace

NescReference::NescReference(const std::string& csv_path) : path_(csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error("cannot open NESC reference file " + csv_path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(csv_path + ": empty file");
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string name;
    while (std::getline(ss, name, ',')) {
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      names.push_back(name);
    }
  }
  std::vector<std::vector<double>> data(names.size());
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    std::stringstream ss(line);
    std::string field;
    std::size_t i = 0;
    while (std::getline(ss, field, ',') && i < names.size()) {
      try {
        data[i].push_back(std::stod(field));
      } catch (const std::exception&) {
        throw std::runtime_error(csv_path + ":" + std::to_string(line_no) + ": not a number: " + field);
      }
      ++i;
    }
    if (i != names.size()) {
      throw std::runtime_error(csv_path + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(names.size()) + " fields, got " + std::to_string(i));
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "time") {
      time_ = data[i];
    } else if (!columns_.count(names[i])) {  // sim_05 repeats its last column: keep the first
      columns_[names[i]] = data[i];
    }
  }
  if (time_.empty()) throw std::runtime_error(csv_path + ": no time column");
}

std::size_t NescReference::nearest_row(double t) const {
  const auto it = std::lower_bound(time_.begin(), time_.end(), t);
  if (it == time_.begin()) return 0;
  if (it == time_.end()) return time_.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - time_.begin());
  return (t - time_[i - 1] <= time_[i] - t) ? i - 1 : i;
}

double NescReference::at(const std::string& column, double t) const {
  const auto it = columns_.find(column);
  if (it == columns_.end()) throw std::runtime_error(path_ + ": no column " + column);
  return it->second[nearest_row(t)];
}

const std::vector<NescSignalMap>& nesc_signal_map() {
  static const std::vector<NescSignalMap> map = {
      {"altitudeMsl_ft", "altitude", 0, 1.0 / kFoot_m, false},
      {"latitude_deg", "latitude", 0, kDeg_per_rad, true},
      {"longitude_deg", "longitude", 0, kDeg_per_rad, true},
      {"eiPosition_ft_X", "position_eci", 0, 1.0 / kFoot_m, false},
      {"eiPosition_ft_Y", "position_eci", 1, 1.0 / kFoot_m, false},
      {"eiPosition_ft_Z", "position_eci", 2, 1.0 / kFoot_m, false},
      {"feVelocity_ft_s_X", "velocity_ned", 0, 1.0 / kFoot_m, false},
      {"feVelocity_ft_s_Y", "velocity_ned", 1, 1.0 / kFoot_m, false},
      {"feVelocity_ft_s_Z", "velocity_ned", 2, 1.0 / kFoot_m, false},
      {"eulerAngle_deg_Roll", "euler_ned", 0, kDeg_per_rad, true},
      {"eulerAngle_deg_Pitch", "euler_ned", 1, kDeg_per_rad, true},
      {"eulerAngle_deg_Yaw", "euler_ned", 2, kDeg_per_rad, true},
      {"bodyAngularRateWrtEi_deg_s_Roll", "omega_body", 0, kDeg_per_rad, false},
      {"bodyAngularRateWrtEi_deg_s_Pitch", "omega_body", 1, kDeg_per_rad, false},
      {"bodyAngularRateWrtEi_deg_s_Yaw", "omega_body", 2, kDeg_per_rad, false},
      {"mach", "mach", 0, 1.0, false},
      {"dynamicPressure_lbf_ft2", "dynamic_pressure", 0, 1.0 / kPsf_Pa, false},
      {"speedOfSound_ft_s", "speed_of_sound", 0, 1.0 / kFoot_m, false},
      {"airDensity_slug_ft3", "air_density", 0, 1.0 / kSlugPerFt3_kg_m3, false},
      {"localGravity_ft_s2", "gravity_magnitude", 0, 1.0 / kFoot_m, false},
  };
  return map;
}

std::vector<NescSignalDiff> compare_with_nesc(const std::string& run_h5, const NescReference& ref) {
  const TrajectoryReader run(run_h5);
  const std::vector<double> time = run.read("time");
  std::vector<NescSignalDiff> diffs;
  for (const auto& m : nesc_signal_map()) {
    if (!ref.has(m.column)) continue;
    const std::vector<double> data = run.read(m.dataset);
    const std::size_t cols = run.columns(m.dataset);
    NescSignalDiff d;
    d.column = m.column;
    d.angle = m.angle;
    for (std::size_t r = 0; r < time.size(); ++r) {
      const double t = time[r];
      if (t > ref.last_time() + 1e-6) break;
      const double mine = data[r * cols + m.index] * m.scale;
      const double theirs = ref.at(m.column, t);
      double diff = mine - theirs;
      if (m.angle) diff = wrap_degrees(diff);
      if (std::abs(diff) > d.max_abs_diff) {
        d.max_abs_diff = std::abs(diff);
        d.max_abs_diff_time = t;
      }
      d.final_abs_diff = std::abs(diff);
    }
    diffs.push_back(d);
  }
  return diffs;
}

}  // namespace rlvsim
