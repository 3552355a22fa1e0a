#include "sim/reference/ascent_optimizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "io/config_reader.h"
#include "model/monotone_cubic.h"
#include "rlvsim/version.h"
#include "sim/config/config_section.h"
#include "sim/config/mission_config.h"
#include "sim/mission/point_mass_mission.h"
#include "solvers/integrator.h"

namespace rlvsim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Watches a point-mass ascent: extrema on the output grid, the events' values.
class AscentWatcher : public OutputSink {
 public:
  explicit AscentWatcher(const PointMassMissionSystem& system) : system_(system) {}
  void on_output(double t, std::span<const double> y) override {
    if (!stack_attached(system_.mode().phase)) return;  // lift-off to separation
    MissionSignals s;
    system_.evaluate(t, y, s, {});
    const Eigen::Vector3d& v = s.flight.v_air_body;
    const double alpha_total = std::atan2(std::hypot(v.y(), v.z()), v.x());
    const double q = s.flight.air.dynamic_pressure_Pa;
    if (q > p.max_dynamic_pressure_Pa) p.max_dynamic_pressure_Pa = q;
    if (q * alpha_total > p.max_q_alpha_Pa_rad) {
      p.max_q_alpha_Pa_rad = q * alpha_total;
      p.max_q_alpha_time_s = t;
    }
  }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    MissionSignals s;
    system_.evaluate(t, y, s, {});
    if (name == "burnout") {
      p.burnout_time_s = t;
      p.burnout_mach = s.flight.air.mach;
      p.burnout_altitude_m = s.flight.geodetic.altitude_m;
    } else if (name == "separation") {
      p.separation_time_s = t;
    } else if (name == "apogee") {
      p.apogee_m = s.flight.geodetic.altitude_m;
    }
  }
  AscentPerformance p;

 private:
  const PointMassMissionSystem& system_;
};

std::string nlopt_result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached (knots converged to relative_tolerance)";
    case nlopt::MAXEVAL_REACHED: return "max_evaluations reached";
    case nlopt::MAXTIME_REACHED: return "maxtime reached";
    default: return "failure (" + std::to_string(static_cast<int>(r)) + ")";
  }
}

}  // namespace

AscentOptimizationSettings parse_ascent_optimization(const ConfigNode& n, const std::string& /*base_directory*/) {
  n.expect_only({"description", "knot_times_s", "max_dynamic_pressure_Pa", "max_q_alpha_Pa_rad", "min_apogee_m",
                 "max_apogee_m", "max_evaluations", "relative_tolerance", "initial_step_rad", "table_step_s",
                 "table_end_s", "min_pitch_rad", "max_pitch_rad", "sample_interval_s", "constraint_margin"});
  AscentOptimizationSettings s;
  if (n.has("knot_times_s")) {
    s.knot_times_s = n.json().at("knot_times_s").get<std::vector<double>>();
    if (s.knot_times_s.size() < 2) throw ConfigError(n.path() + "/knot_times_s", "expected at least two knot times");
    for (std::size_t i = 1; i < s.knot_times_s.size(); ++i) {
      if (!(s.knot_times_s[i] > s.knot_times_s[i - 1])) {
        throw ConfigError(n.path() + "/knot_times_s", "knot times must increase strictly");
      }
    }
  }
  s.max_dynamic_pressure_Pa = n.in_range("max_dynamic_pressure_Pa", 1.0, 1e7, s.max_dynamic_pressure_Pa);
  s.max_q_alpha_Pa_rad = n.in_range("max_q_alpha_Pa_rad", 1.0, 1e7, s.max_q_alpha_Pa_rad);
  s.min_apogee_m = n.in_range("min_apogee_m", 0.0, 1e7, s.min_apogee_m);
  s.max_apogee_m = n.in_range("max_apogee_m", s.min_apogee_m, 1e7, s.max_apogee_m);
  s.max_evaluations = static_cast<int>(n.in_range("max_evaluations", 1.0, 1e6, s.max_evaluations));
  s.relative_tolerance = n.in_range("relative_tolerance", 1e-12, 1.0, s.relative_tolerance);
  s.initial_step_rad = n.in_range("initial_step_rad", 1e-6, 1.0, s.initial_step_rad);
  s.table_step_s = n.in_range("table_step_s", 1e-3, 100.0, s.table_step_s);
  s.table_end_s = n.in_range("table_end_s", s.knot_times_s.back(), 1e5, std::max(s.table_end_s, s.knot_times_s.back()));
  s.min_pitch_rad = n.in_range("min_pitch_rad", -std::numbers::pi / 2, std::numbers::pi / 2, s.min_pitch_rad);
  s.max_pitch_rad = n.in_range("max_pitch_rad", s.min_pitch_rad, std::numbers::pi / 2, s.max_pitch_rad);
  s.sample_interval_s = n.in_range("sample_interval_s", 1e-3, 10.0, s.sample_interval_s);
  s.constraint_margin = n.in_range("constraint_margin", 0.0, 0.5, s.constraint_margin);
  return s;
}

AscentOptimizer::AscentOptimizer(const SimConfig& config) : config_(config) {
  if (!config_.mission) throw ConfigError("/mission", "the ascent optimiser needs a mission config");
  const ConfigNode root(config_.source);
  if (root.has("optimize")) {
    settings_ = section<AscentOptimizationSettings>(root, "optimize", config_.base_directory, parse_ascent_optimization);
  }
  const auto& g = config_.mission->gnc.ascent_guidance;
  if (g.schedule != SteeringSchedule::kTimeSinceLiftoff) {
    throw ConfigError("/mission/gnc/ascent_guidance/schedule", "the optimiser steers against time_since_liftoff");
  }
  if (!(settings_.knot_times_s.front() > g.vertical_rise_end)) {
    throw ConfigError("/optimize/knot_times_s", "the first knot must come after the vertical rise (" +
                                                    fmt::format("{} s", g.vertical_rise_end) + ")");
  }
}

std::vector<double> AscentOptimizer::initial_knots() const {
  const auto& g = config_.mission->gnc.ascent_guidance;
  std::vector<double> k;
  for (double t : settings_.knot_times_s) k.push_back(g.pitch_rad.at(t));
  return k;
}

AscentGuidanceParameters AscentOptimizer::steering(const std::vector<double>& knot_pitch_rad) const {
  const AscentGuidanceParameters& base = config_.mission->gnc.ascent_guidance;
  std::vector<double> x{base.vertical_rise_end}, y{std::numbers::pi / 2};
  for (std::size_t i = 0; i < knot_pitch_rad.size(); ++i) {
    x.push_back(settings_.knot_times_s[i]);
    y.push_back(knot_pitch_rad[i]);
  }
  const MonotoneCubic pitch(x, y);
  std::vector<double> t;
  for (double ti = 0.0; ti < settings_.table_end_s + 1e-9; ti += settings_.table_step_s) t.push_back(ti);
  if (t.back() < settings_.table_end_s - 1e-9) t.push_back(settings_.table_end_s);
  // The end of the vertical rise is a knot of the table (pitch 90 deg up to it).
  if (std::find(t.begin(), t.end(), base.vertical_rise_end) == t.end()) {
    t.insert(std::upper_bound(t.begin(), t.end(), base.vertical_rise_end), base.vertical_rise_end);
  }
  std::vector<double> p, yaw, roll;
  for (double ti : t) {
    p.push_back(pitch(ti));
    yaw.push_back(base.yaw_rad.at(ti));
    roll.push_back(base.roll_rad.at(ti));
  }
  AscentGuidanceParameters out = base;
  const TableAxis axis{"time_since_liftoff_s", t, EdgePolicy::kClamp, base.pitch_rad.axis(0).interpolation};
  out.pitch_rad = Table("pitch_rad", {axis}, p);
  out.yaw_rad = Table("yaw_rad", {axis}, yaw);
  out.roll_rad = Table("roll_rad", {axis}, roll);
  return out;
}

AscentPerformance AscentOptimizer::fly(const AscentGuidanceParameters& steering) const {
  SimConfig c = config_;
  auto mission = std::make_shared<MissionConfig>(*config_.mission);
  mission->gnc.ascent_guidance = steering;
  c.mission = mission;
  c.dynamics = Dynamics::kPointMass;
  c.solver.output_interval = settings_.sample_interval_s;
  PointMassMissionSystem system(c);
  system.set_stop_at_apogee(true);
  AscentWatcher watcher(system);
  std::vector<double> y = system.initial_state();
  RunResult r;
  try {
    r = make_integrator(c.solver)->integrate(system, 0.0, y, c.stop.time_s, watcher);
  } catch (const std::exception& e) {
    r.success = false;
    r.message = e.what();
  }
  AscentPerformance p = watcher.p;
  p.success = r.success && r.stopped_by_event && p.burnout_time_s > 0.0;
  if (!p.success) p.message = r.success ? "the ascent did not reach apogee" : r.message;
  return p;
}

namespace {

/// The optimisation problem as COBYLA sees it: one flight per distinct x (the
/// objective and the four constraints read the same run), and the best flight
/// that met every constraint, since COBYLA's last point may violate one by a
/// little (it converges to feasibility, it does not stay feasible).
class SteeringProblem {
 public:
  using Fly = std::function<AscentPerformance(const std::vector<double>&)>;
  using Progress = std::function<void(int, const AscentPerformance&)>;

  SteeringProblem(const AscentOptimizationSettings& s, std::size_t n, Fly fly, const Progress& progress)
      : s_(s), n_(n), fly_(std::move(fly)), progress_(progress) {}

  bool meets_constraints(const AscentPerformance& p) const {
    return p.success && p.max_dynamic_pressure_Pa <= s_.max_dynamic_pressure_Pa &&
           p.max_q_alpha_Pa_rad <= s_.max_q_alpha_Pa_rad && p.apogee_m >= s_.min_apogee_m &&
           p.apogee_m <= s_.max_apogee_m;
  }

  const AscentPerformance& performance(const double* x) {
    if (x_.size() != n_ || !std::equal(x_.begin(), x_.end(), x)) {
      x_.assign(x, x + n_);
      p_ = fly_(x_);
      ++evaluations_;
      if (meets_constraints(p_) && p_.burnout_mach > best_feasible_mach_) {
        best_feasible_mach_ = p_.burnout_mach;
        best_feasible_x_ = x_;
      }
      if (progress_) progress_(evaluations_, p_);
    }
    return p_;
  }

  /// The four inequality constraints (<= 0 when met). COBYLA sees the limits
  /// tightened by the margin, so that its converged point, which may cross a
  /// constraint by a little, meets the true limits. A failed flight scores as
  /// infeasible (COBYLA needs finite values).
  std::vector<std::function<double(const double*)>> constraints() {
    const double apogee_margin_m = s_.constraint_margin * (s_.max_apogee_m - s_.min_apogee_m);
    const double q_limit_Pa = s_.max_dynamic_pressure_Pa * (1 - s_.constraint_margin);
    const double q_alpha_limit_Pa_rad = s_.max_q_alpha_Pa_rad * (1 - s_.constraint_margin);
    return {
        [this, q_limit_Pa](const double* x) {
          const auto& p = performance(x);
          return p.success ? p.max_dynamic_pressure_Pa / q_limit_Pa - 1.0 : 10.0;
        },
        [this, q_alpha_limit_Pa_rad](const double* x) {
          const auto& p = performance(x);
          return p.success ? p.max_q_alpha_Pa_rad / q_alpha_limit_Pa_rad - 1.0 : 10.0;
        },
        [this, apogee_margin_m](const double* x) {
          const auto& p = performance(x);
          return p.success ? (s_.min_apogee_m + apogee_margin_m - p.apogee_m) / 1000.0 : 10.0;
        },
        [this, apogee_margin_m](const double* x) {
          const auto& p = performance(x);
          return p.success ? (p.apogee_m - s_.max_apogee_m + apogee_margin_m) / 1000.0 : 10.0;
        },
    };
  }

  /// The objective: burn-out Mach, 0 for a failed flight.
  double objective(const double* x) {
    const auto& p = performance(x);
    return p.success ? p.burnout_mach : 0.0;
  }

  int evaluations() const { return evaluations_; }
  const std::vector<double>& best_feasible_x() const { return best_feasible_x_; }

 private:
  const AscentOptimizationSettings& s_;
  std::size_t n_;
  Fly fly_;
  const Progress& progress_;
  std::vector<double> x_;
  AscentPerformance p_;
  int evaluations_ = 0;
  std::vector<double> best_feasible_x_;
  double best_feasible_mach_ = -1.0;
};

/// Runs COBYLA from x0 (clamped to the bounds) and returns its last point and
/// the name of its result.
std::pair<std::vector<double>, std::string> run_cobyla(SteeringProblem& problem, const AscentOptimizationSettings& s,
                                                       std::vector<double> x) {
  using Fn = std::function<double(const double*)>;
  Fn objective = [&problem](const double* xi) { return problem.objective(xi); };
  std::vector<Fn> constraints = problem.constraints();
  const auto trampoline = [](unsigned, const double* xi, double*, void* data) {
    return (*static_cast<Fn*>(data))(xi);
  };
  const std::size_t n = x.size();
  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(n));
  opt.set_max_objective(trampoline, &objective);
  for (auto& c : constraints) opt.add_inequality_constraint(trampoline, &c, 1e-4);
  opt.set_lower_bounds(std::vector<double>(n, s.min_pitch_rad));
  opt.set_upper_bounds(std::vector<double>(n, s.max_pitch_rad));
  opt.set_xtol_rel(s.relative_tolerance);
  opt.set_maxeval(s.max_evaluations);
  opt.set_initial_step(s.initial_step_rad);
  for (double& xi : x) xi = std::clamp(xi, s.min_pitch_rad, s.max_pitch_rad);
  double best = 0.0;
  nlopt::result result;
  try {
    result = opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
  }
  return {x, result == nlopt::ROUNDOFF_LIMITED ? "roundoff limited" : nlopt_result_name(result)};
}

}  // namespace

AscentOptimizationResult AscentOptimizer::optimize(
    const std::function<void(int, const AscentPerformance&)>& progress) const {
  AscentOptimizationResult out;
  const std::vector<double> x0 = initial_knots();
  out.initial = fly(steering(x0));
  SteeringProblem problem(
      settings_, x0.size(), [this](const std::vector<double>& x) { return fly(steering(x)); }, progress);
  auto [x, result_name] = run_cobyla(problem, settings_, x0);
  out.nlopt_result = result_name;
  if (!problem.best_feasible_x().empty()) x = problem.best_feasible_x();
  out.knot_pitch_rad = x;
  out.guidance = steering(x);
  out.optimum = fly(out.guidance);
  out.evaluations = problem.evaluations();
  out.feasible = problem.meets_constraints(out.optimum);
  return out;
}

std::string write_steering_files(const std::string& json_path, const AscentOptimizationResult& r,
                                 const AscentOptimizationSettings& s, const std::string& source_config) {
  std::filesystem::path json_file(json_path);
  std::filesystem::path csv_file = json_file;
  csv_file.replace_extension(".csv");
  const AscentGuidanceParameters& g = r.guidance;
  const auto& t = g.pitch_rad.axes().front().breakpoints;
  {
    std::ofstream csv(csv_file);
    if (!csv) throw std::runtime_error("cannot write " + csv_file.string());
    csv << "# WBRV ascent steering table: OPTIMISED by `rlvsim optimize` (sim/reference/ascent_optimizer.h), rlvsim "
        << kGitDescribe << "\n"
        << "# from " << source_config << ": maximum burn-out Mach (point mass) subject to q <= "
        << s.max_dynamic_pressure_Pa << " Pa, |q alpha| <= " << s.max_q_alpha_Pa_rad << " Pa rad, apogee in ["
        << s.min_apogee_m << ", " << s.max_apogee_m << "] m; see " << json_file.filename().string() << "\n"
        << "# angles: 3-2-1 Euler angles of the commanded body w.r.t. the launch-point NED frame frozen at lift-off"
           " (model/ascent_guidance.h)\n"
        << "# units: time_s [s] since lift-off; pitch_deg, yaw_deg, roll_deg [deg]\n"
        << "time_s,pitch_deg,yaw_deg,roll_deg\n";
    for (double ti : t) {
      csv << fmt::format("{:.6g},{:.9f},{:.9f},{:.9f}\n", ti, g.pitch_rad.at(ti) / kDeg, g.yaw_rad.at(ti) / kDeg,
                         g.roll_rad.at(ti) / kDeg);
    }
  }
  const auto perf = [](const AscentPerformance& p) {
    return nlohmann::json{{"burnout_mach", p.burnout_mach},
                          {"burnout_time_s", p.burnout_time_s},
                          {"burnout_altitude_m", p.burnout_altitude_m},
                          {"separation_time_s", p.separation_time_s},
                          {"apogee_m", p.apogee_m},
                          {"max_dynamic_pressure_Pa", p.max_dynamic_pressure_Pa},
                          {"max_q_alpha_Pa_rad", p.max_q_alpha_Pa_rad},
                          {"max_q_alpha_time_s", p.max_q_alpha_time_s}};
  };
  std::vector<double> knots_deg;
  for (double k : r.knot_pitch_rad) knots_deg.push_back(k / kDeg);
  nlohmann::json j = {
      {"description", "open loop, optimised steering angles against time since lift-off (" +
                          csv_file.filename().string() + "); vertical rise " + fmt::format("{} s", g.vertical_rise_end)},
      {"provenance", "written by `rlvsim optimize` (rlvsim " + std::string(kGitDescribe) + ") from " + source_config +
                         ": point-mass trajectory optimisation (paper section 4), NLopt COBYLA; no third-party data"},
      {"schedule", "time_since_liftoff"},
      {"vertical_rise_end_s", g.vertical_rise_end},
      {"steering_file", csv_file.filename().string()},
      {"interpolation", to_string(g.pitch_rad.dimensions() == 1 ? g.pitch_rad.axis(0).interpolation
                                                                 : TableInterpolation::kLinear)},
      {"optimization",
       {{"objective", "maximise Mach at burn-out"},
        {"constraints",
         {{"max_dynamic_pressure_Pa", s.max_dynamic_pressure_Pa},
          {"max_q_alpha_Pa_rad", s.max_q_alpha_Pa_rad},
          {"min_apogee_m", s.min_apogee_m},
          {"max_apogee_m", s.max_apogee_m}}},
        {"knot_times_s", s.knot_times_s},
        {"knot_pitch_deg", knots_deg},
        {"algorithm", "NLopt LN_COBYLA"},
        {"evaluations", r.evaluations},
        {"result", r.nlopt_result},
        {"feasible", r.feasible},
        {"initial_guess", perf(r.initial)},
        {"optimum", perf(r.optimum)}}}};
  std::ofstream out(json_file);
  if (!out) throw std::runtime_error("cannot write " + json_file.string());
  out << j.dump(2) << "\n";
  return csv_file.string();
}

}  // namespace rlvsim
