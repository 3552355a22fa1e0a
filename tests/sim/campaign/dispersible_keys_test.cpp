// Every quantity made dispersible for the Monte Carlo (issue 6, part 1) is a
// config key that apply_dispersion (sim/campaign/dispersion.h) can set, after which
// parse_config and make_system build the mission and it flies, differently
// from the nominal and in the direction physics says. Each case disperses one
// key of config/wbrv/mission.json through a one-parameter spec (normal,
// sigma 0: the sample is the mean) and compares with the nominal flight.
//
// Truth (each a physical argument, not a number from this code):
//  - thrust scale 1.02: more impulse, so a higher speed at burn-out;
//  - burn-rate scale 1.05: the burn-out event at T0 / 1.05, T0 = 91 s (the
//    last row of config/wbrv/booster/hs9_motor.csv);
//  - stack axial-force scale 1.2: more drag in the ascent, a lower speed at
//    burn-out;
//  - winged-body drag scale 1.2: the glide loses energy faster, so the
//    vehicle lands sooner after separation;
//  - winged-body CG 5 cm forward: a larger nose-down moment to trim, so the
//    elevons trim further trailing edge up (more negative) on average;
//  - pad attitude offset: the initial attitude is the nominal one rotated by
//    exactly that angle; pad rate offset: the initial body rate is the
//    nominal plus exactly the offset (rotation identities);
//  - inertia scale 1.5 with a pitch attitude offset at lift-off: the same
//    control moment turns a larger inertia more slowly, so the body rate that
//    corrects the offset is smaller just after lift-off;
//  - wind scale 0 and a wind perturbation change the landing point; zero
//    perturbation amplitudes give the nominal flight bit for bit.
// The point-mass mode flies most cases (0.5 s a flight); the rotational cases
// fly the 6-DOF ascent only (stop after 10 s).

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.h"
#include "model/rotation.h"
#include "sim/campaign/dispersion.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"

namespace rlvsim {
namespace {

const std::string kDataDir = std::string(RLVSIM_SOURCE_DIR) + "/config/wbrv";

/// First occurrence of each event (time and state) and chosen signal
/// columns at every output row ("name" for column 0, "name:k" for column k).
class Recorder : public OutputSink {
 public:
  Recorder(const RecordableSystem& system, const std::vector<std::string>& signals) : system_(system) {
    std::size_t offset = 0;
    for (const SignalSpec& s : system.signal_specs()) {
      for (const std::string& key : signals) {
        const std::size_t colon = key.find(':');
        const std::size_t column = colon == std::string::npos ? 0 : std::stoul(key.substr(colon + 1));
        if (s.name == key.substr(0, colon) && column < s.columns) offsets_[key] = offset + column;
      }
      offset += s.columns;
    }
    row_.resize(offset);
    for (const std::string& key : signals) REQUIRE_MESSAGE(offsets_.count(key), "no signal " << key);
  }
  void on_output(double t, std::span<const double> y) override {
    system_.signal_row(t, y, row_);
    for (const auto& [name, offset] : offsets_) series[name].push_back(row_[offset]);
    times.push_back(t);
  }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    if (!events.count(name)) events[name] = {t, std::vector<double>(y.begin(), y.end())};
  }
  std::map<std::string, std::pair<double, std::vector<double>>> events;
  std::map<std::string, std::vector<double>> series;
  std::vector<double> times;

 private:
  const RecordableSystem& system_;
  std::map<std::string, std::size_t> offsets_;
  std::vector<double> row_;
};

struct Flight {
  std::unique_ptr<RecordableSystem> system;
  std::unique_ptr<Recorder> recorder;
  std::vector<double> y0;
  bool success = false;
  std::string message;
  double t_end = 0.0;

  double event_time(const std::string& name) const {
    REQUIRE_MESSAGE(recorder->events.count(name), "no event " << name);
    return recorder->events.at(name).first;
  }
  /// [m/s] inertial speed at an event.
  double speed_at(const std::string& name) const {
    const StateBlock v = system->layout().block("velocity_eci");
    const std::vector<double>& y = recorder->events.at(name).second;
    return v.vec<3>(std::span<const double>(y)).norm();
  }
};

/// The mission with `dispersed` (pointer -> value, set through a sigma-0
/// normal parameter) applied, flown until stop_s (0: the config's stop).
Flight fly(const std::map<std::string, double>& dispersed, const std::string& dynamics, double stop_s = 0.0,
           const std::vector<std::string>& signals = {}) {
  nlohmann::json config = read_json_file(kDataDir + "/mission.json");
  config["dynamics"] = dynamics;
  if (stop_s > 0.0) config["stop"]["time_s"] = stop_s;
  nlohmann::json spec = {{"runs", 1}, {"parameters", nlohmann::json::array()}};
  for (const auto& [path, value] : dispersed) {
    spec["parameters"].push_back(
        {{"path", path}, {"distribution", "normal"}, {"mean", value}, {"sigma", 0.0}, {"mode", "set"}});
  }
  if (dispersed.empty()) {  // the nominal flight through the same path: a key set to its own value
    spec["parameters"].push_back(
        {{"path", "/mission/motor/thrust_scale"}, {"distribution", "normal"}, {"mean", 1.0}, {"sigma", 0.0}});
  }
  const DispersionSpec d = parse_dispersion(ConfigNode(spec, "/dispersion"));
  const std::vector<double> samples = sample_run(d, 0);
  const SimConfig sim = parse_config(apply_dispersion(config, kDataDir, d, samples), kDataDir);
  Flight f;
  f.system = make_system(sim);
  f.recorder = std::make_unique<Recorder>(*f.system, signals);
  f.y0 = f.system->initial_state();
  std::vector<double> y = f.y0;
  const RunResult r = make_integrator(sim.solver)->integrate(*f.system, 0.0, y, sim.stop.time_s, *f.recorder);
  f.success = r.success;
  f.message = r.message;
  f.t_end = r.t_end;
  return f;
}

constexpr double kNominalBurnTime_s = 91.0;  // last row of config/wbrv/booster/hs9_motor.csv
/// [s] event location: CVODE's root-finding resolves a linear g to ~1e-10 s.
constexpr double kEventTime_s = 1e-6;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("Motor thrust scale 1.02 raises the burn-out speed; burn-rate scale 1.05 ends the burn at 91 s / 1.05") {
  const Flight nominal = fly({}, "point_mass", 100.0);
  const Flight thrust = fly({{"/mission/motor/thrust_scale", 1.02}}, "point_mass", 100.0);
  const Flight rate = fly({{"/mission/motor/burn_rate_scale", 1.05}}, "point_mass", 100.0);
  REQUIRE(nominal.success);
  REQUIRE(thrust.success);
  REQUIRE(rate.success);
  CHECK(std::abs(nominal.event_time("burnout") - kNominalBurnTime_s) <= kEventTime_s);
  CHECK(std::abs(thrust.event_time("burnout") - kNominalBurnTime_s) <= kEventTime_s);
  CHECK(std::abs(rate.event_time("burnout") - kNominalBurnTime_s / 1.05) <= kEventTime_s);
  MESSAGE("burn-out speed: nominal " << nominal.speed_at("burnout") << " m/s, thrust x1.02 "
                                     << thrust.speed_at("burnout") << " m/s, burn rate x1.05 "
                                     << rate.speed_at("burnout") << " m/s");
  CHECK(thrust.speed_at("burnout") > nominal.speed_at("burnout") + 10.0);
}

TEST_CASE("A stack axial-force scale of 1.2 lowers the burn-out speed") {
  const Flight nominal = fly({}, "point_mass", 100.0);
  const Flight draggy = fly({{"/mission/stack_aero/uncertainty/CA/scale", 1.2}}, "point_mass", 100.0);
  REQUIRE(draggy.success);
  MESSAGE("burn-out speed: nominal " << nominal.speed_at("burnout") << " m/s, CA x1.2 " << draggy.speed_at("burnout"));
  CHECK(draggy.speed_at("burnout") < nominal.speed_at("burnout") - 1.0);
}

TEST_CASE("A winged-body drag scale of 1.2 shortens the glide") {
  const Flight nominal = fly({}, "point_mass");
  const Flight draggy = fly({{"/mission/winged_body_aero/uncertainty/CD/scale", 1.2}}, "point_mass");
  REQUIRE(nominal.success);
  REQUIRE(draggy.success);
  const double glide_nominal = nominal.event_time("touchdown") - nominal.event_time("separation");
  const double glide_draggy = draggy.event_time("touchdown") - draggy.event_time("separation");
  MESSAGE("glide time: nominal " << glide_nominal << " s, CD x1.2 " << glide_draggy << " s");
  CHECK(glide_draggy < glide_nominal - 5.0);
}

TEST_CASE("A winged-body CG 5 cm forward trims the elevons further trailing edge up") {
  const std::vector<std::string> signals{"trim_elevon_inner_left", "mach"};
  const Flight nominal = fly({}, "point_mass", 0.0, signals);
  const Flight forward = fly({{"/mission/winged_body_mass/cg_offset_body_m/0", 0.05}}, "point_mass", 0.0, signals);
  REQUIRE(forward.success);
  // Mean elevon trim over the aerodynamic glide (after aero handover, before touchdown).
  auto mean_trim = [](const Flight& f) {
    const double t0 = f.event_time("aero_handover"), t1 = f.event_time("touchdown");
    double sum = 0.0;
    int n = 0;
    const auto& e = f.recorder->series.at("trim_elevon_inner_left");
    for (std::size_t i = 0; i < f.recorder->times.size(); ++i) {
      if (f.recorder->times[i] > t0 && f.recorder->times[i] < t1) {
        sum += e[i];
        ++n;
      }
    }
    return sum / n;
  };
  MESSAGE("mean inner elevon trim: nominal " << mean_trim(nominal) << " rad, CG +5 cm " << mean_trim(forward));
  CHECK(mean_trim(forward) < mean_trim(nominal));
}

TEST_CASE("Pad attitude and rate offsets rotate the initial state by exactly the offset") {
  const Flight nominal = fly({}, "six_dof", 1.0);
  const Flight offset = fly({{"/initial/attitude_offset_rad/1", 0.01}, {"/initial/omega_offset_body_rad_s/2", 0.002}},
                            "six_dof", 1.0);
  REQUIRE(offset.success);
  const StateBlock q = nominal.system->layout().block("q_eci_to_body");
  const StateBlock w = nominal.system->layout().block("omega_body");
  const Quaternion q0 = q.vec<4>(std::span<const double>(nominal.y0));
  const Quaternion q1 = q.vec<4>(std::span<const double>(offset.y0));
  // C_nominal_to_offset = C1 C0^T must be a pure pitch rotation of 0.01 rad.
  const Eigen::Matrix3d C = dcm_a_to_b(q1) * dcm_a_to_b(q0).transpose();
  const Eigen::Vector3d euler = euler321_from_dcm(C);
  constexpr double kRotationRoundoff = 1e-12;  // [rad] products of unit quaternions
  CHECK(std::abs(euler.x()) <= kRotationRoundoff);
  CHECK(std::abs(euler.y() - 0.01) <= kRotationRoundoff);
  CHECK(std::abs(euler.z()) <= kRotationRoundoff);
  // Rate: nominal omega (Earth rate in the rotated axes) plus the offset.
  const Eigen::Vector3d omega_e_body0 = w.vec<3>(std::span<const double>(nominal.y0));
  const Eigen::Vector3d expected = C * omega_e_body0 + Eigen::Vector3d(0.0, 0.0, 0.002);
  CHECK((w.vec<3>(std::span<const double>(offset.y0)) - expected).norm() <= kRotationRoundoff);
}

TEST_CASE("A larger inertia corrects a pad attitude offset more slowly after lift-off") {
  const std::vector<std::string> signals{"omega_body:1"};
  const std::map<std::string, double> tilt{{"/initial/attitude_offset_rad/1", 0.02}};
  std::map<std::string, double> heavy = tilt;
  heavy["/mission/stack_mass/inertia_scale"] = 1.5;
  const Flight nominal = fly({}, "six_dof", 4.0, signals);
  const Flight light_flight = fly(tilt, "six_dof", 4.0, signals);
  const Flight heavy_flight = fly(heavy, "six_dof", 4.0, signals);
  REQUIRE(light_flight.success);
  REQUIRE(heavy_flight.success);
  // Peak |pitch-rate deviation from the nominal flight| within 1.5 s of lift-off
  // (the same output grid in all three runs: rows by index).
  auto peak = [&](const Flight& f) {
    const double t0 = f.event_time("liftoff");
    const auto& q = f.recorder->series.at("omega_body:1");
    const auto& q_nominal = nominal.recorder->series.at("omega_body:1");
    double largest = 0.0;
    for (std::size_t i = 0; i < std::min(q.size(), q_nominal.size()); ++i) {
      const double t = f.recorder->times[i];
      if (t > t0 && t < t0 + 1.5 && t == nominal.recorder->times[i]) largest = std::max(largest, std::abs(q[i] - q_nominal[i]));
    }
    return largest;
  };
  MESSAGE("peak pitch-rate correction: inertia x1 " << peak(light_flight) << " rad/s, x1.5 " << peak(heavy_flight));
  CHECK(peak(light_flight) > 1e-4);
  CHECK(peak(heavy_flight) < peak(light_flight));
}

TEST_CASE("Wind scale and wind perturbation change the landing; zero amplitudes leave the flight bit for bit") {
  const Flight nominal = fly({}, "point_mass");
  const Flight calm = fly({{"/wind/scale", 0.0}}, "point_mass");
  const Flight gust = fly({{"/wind/perturbation/east_amplitudes/0", 2.0}}, "point_mass");
  const Flight zero = fly({{"/wind/perturbation/east_amplitudes/0", 0.0}}, "point_mass");
  REQUIRE(calm.success);
  REQUIRE(gust.success);
  const std::vector<double>& yn = nominal.recorder->events.at("touchdown").second;
  const std::vector<double>& yc = calm.recorder->events.at("touchdown").second;
  const std::vector<double>& yg = gust.recorder->events.at("touchdown").second;
  const std::vector<double>& yz = zero.recorder->events.at("touchdown").second;
  const StateBlock r = nominal.system->layout().block("position_eci");
  const auto pos = [&](const std::vector<double>& y) { return r.vec<3>(std::span<const double>(y)); };
  MESSAGE("touch-down moves by " << (pos(yc) - pos(yn)).norm() << " m without wind, "
                                 << (pos(yg) - pos(yn)).norm() << " m with an east perturbation mode 0 of 2 sigma");
  CHECK((pos(yc) - pos(yn)).norm() > 100.0);
  CHECK((pos(yg) - pos(yn)).norm() > 100.0);
  REQUIRE(yz.size() == yn.size());
  for (std::size_t i = 0; i < yn.size(); ++i) CHECK(same_bits(yz[i], yn[i]));
  CHECK(same_bits(zero.event_time("touchdown"), nominal.event_time("touchdown")));
}

}  // namespace rlvsim
