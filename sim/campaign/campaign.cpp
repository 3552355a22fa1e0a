#include "sim/campaign/campaign.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "io/config_reader.h"
#include "rlvsim/version.h"
#include "sim/run/job.h"
#include "sim/config/sim_config.h"
#include "solvers/integrator.h"

namespace rlvsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Output indices (campaign_output_specs() order).
enum Output : std::size_t {
  kTouchdownTime, kTouchdownLatitude, kTouchdownLongitude, kTouchdownDownrange, kTouchdownCrossrange,
  kApogeeAltitude, kApogeeTime, kMaxDynamicPressure, kMaxQAlphaAscent, kMaxQAlphaDescent, kMaxHeatFlux,
  kMaxHeatFluxAscent, kMaxHeatFluxDescent,
  kBoosterImpactTime, kBoosterImpactLatitude, kBoosterImpactLongitude, kBoosterImpactDownrange,
  kEndTime, kSolverSteps, kRhsEvaluations, kOutputCount
};

/// Records the extrema of a run (file comment of campaign.h); writes nothing.
class CampaignExtremaSink : public OutputSink {
 public:
  CampaignExtremaSink(const RecordableSystem& system, const std::vector<CampaignSurface>& surfaces,
                      const std::atomic<int>* interrupt_signal)
      : system_(system), interrupt_signal_(interrupt_signal), outputs_(kOutputCount + 2 * surfaces.size(), kNaN) {
    std::size_t offset = 0;
    const std::vector<SignalSpec> specs = system.signal_specs();
    const std::vector<bool> kinematic = system.kinematic_signals();
    std::vector<bool> column_kinematic;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (specs[i].columns == 1) {
        columns_.emplace_back(specs[i].name, offset);
        column_kinematic.push_back(kinematic[i]);
      }
      offset += specs[i].columns;
    }
    row_.resize(offset);
    // Every signal read here is kinematic in the mission (altitude, ranges,
    // q, q-alpha, heat flux, deflections, saturation flags, booster): then
    // the rows need no evaluation of the loads or the control laws
    // (RecordableSystem::kinematic_signal_row(), same numbers).
    const auto kinematic_column = [&](const std::optional<std::size_t>& c) {
      if (!c) return true;
      for (std::size_t k = 0; k < columns_.size(); ++k) {
        if (columns_[k].second == *c) return static_cast<bool>(column_kinematic[k]);
      }
      return false;
    };
    altitude_ = column("altitude");
    latitude_ = column("latitude");
    longitude_ = column("longitude");
    downrange_ = column("downrange");
    crossrange_ = column("crossrange");
    qbar_ = column("dynamic_pressure");
    q_alpha_ = column("q_alpha");
    heat_flux_ = column("heat_flux");
    booster_latitude_ = column("booster_latitude");
    booster_longitude_ = column("booster_longitude");
    booster_downrange_ = column("booster_downrange");
    for (const CampaignSurface& s : surfaces) {
      // A dispersed run has the nominal's signals; a surface it lacks stays NaN.
      deflection_.push_back(column(s.deflection_signal));
      saturation_.push_back(s.saturation_signal.empty() ? std::nullopt : column(s.saturation_signal));
    }
    kinematic_rows_ = true;
    for (const auto& c : {altitude_, latitude_, longitude_, downrange_, crossrange_, qbar_, q_alpha_, heat_flux_,
                          booster_latitude_, booster_longitude_, booster_downrange_}) {
      kinematic_rows_ = kinematic_rows_ && kinematic_column(c);
    }
    for (const auto& c : deflection_) kinematic_rows_ = kinematic_rows_ && kinematic_column(c);
    for (const auto& c : saturation_) kinematic_rows_ = kinematic_rows_ && kinematic_column(c);
  }

  void on_output(double t, std::span<const double> y) override {
    evaluate_row(t, y);
    update_maxima(t);
  }

  void on_event(const std::string& name, double t, std::span<const double> y) override {
    evaluate_row(t, y);
    update_maxima(t);
    if (name == "apogee" && !after_apogee_) {
      after_apogee_ = true;
      outputs_[kApogeeAltitude] = value(altitude_);
      outputs_[kApogeeTime] = t;
    } else if (name == "touchdown" && std::isnan(outputs_[kTouchdownTime])) {
      outputs_[kTouchdownTime] = t;
      outputs_[kTouchdownLatitude] = value(latitude_);
      outputs_[kTouchdownLongitude] = value(longitude_);
      outputs_[kTouchdownDownrange] = value(downrange_);
      outputs_[kTouchdownCrossrange] = value(crossrange_);
    } else if (name == "booster_impact" && std::isnan(outputs_[kBoosterImpactTime])) {
      outputs_[kBoosterImpactTime] = t;
      outputs_[kBoosterImpactLatitude] = value(booster_latitude_);
      outputs_[kBoosterImpactLongitude] = value(booster_longitude_);
      outputs_[kBoosterImpactDownrange] = value(booster_downrange_);
    }
  }

  bool stop_requested() const override {
    return interrupt_signal_ != nullptr && interrupt_signal_->load(std::memory_order_relaxed) != 0;
  }

  /// The outputs, with the apogee from the grid if there was no apogee event.
  std::vector<double> outputs() const {
    std::vector<double> out = outputs_;
    if (std::isnan(out[kApogeeAltitude]) && highest_ > -std::numeric_limits<double>::infinity()) {
      out[kApogeeAltitude] = highest_;
      out[kApogeeTime] = highest_time_;
    }
    return out;
  }

 private:
  std::optional<std::size_t> column(const std::string& name) const {
    for (const auto& [n, offset] : columns_) {
      if (n == name) return offset;
    }
    return std::nullopt;
  }
  double value(const std::optional<std::size_t>& c) const { return c ? row_[*c] : kNaN; }
  void evaluate_row(double t, std::span<const double> y) {
    if (kinematic_rows_) {
      system_.kinematic_signal_row(t, y, row_);
    } else {
      system_.signal_row(t, y, row_);
    }
  }
  static void keep_max(double& m, double v) {
    if (std::isnan(m) || v > m) m = v;
  }
  void update_maxima(double t) {
    if (altitude_ && row_[*altitude_] > highest_) {
      highest_ = row_[*altitude_];
      highest_time_ = t;
    }
    if (qbar_) keep_max(outputs_[kMaxDynamicPressure], row_[*qbar_]);
    if (q_alpha_) keep_max(outputs_[after_apogee_ ? kMaxQAlphaDescent : kMaxQAlphaAscent], std::abs(row_[*q_alpha_]));
    if (heat_flux_) {
      keep_max(outputs_[kMaxHeatFlux], row_[*heat_flux_]);
      keep_max(outputs_[after_apogee_ ? kMaxHeatFluxDescent : kMaxHeatFluxAscent], row_[*heat_flux_]);
    }
    for (std::size_t k = 0; k < deflection_.size(); ++k) {
      if (deflection_[k]) keep_max(outputs_[kOutputCount + 2 * k], std::abs(row_[*deflection_[k]]));
      if (!saturation_[k]) continue;
      double& total = outputs_[kOutputCount + 2 * k + 1];
      if (std::isnan(total)) total = 0.0;
      // Left sum: the interval since the previous row counts if the actuator was saturated at its start.
      if (!std::isnan(previous_t_) && was_saturated_[k]) total += t - previous_t_;
    }
    was_saturated_.resize(deflection_.size());
    for (std::size_t k = 0; k < saturation_.size(); ++k) {
      was_saturated_[k] = saturation_[k] && row_[*saturation_[k]] > 0.5;
    }
    previous_t_ = t;
  }

  const RecordableSystem& system_;
  const std::atomic<int>* interrupt_signal_;
  std::vector<std::pair<std::string, std::size_t>> columns_;
  std::vector<double> row_;
  std::vector<double> outputs_;
  std::optional<std::size_t> altitude_, latitude_, longitude_, downrange_, crossrange_, qbar_, q_alpha_, heat_flux_,
      booster_latitude_, booster_longitude_, booster_downrange_;
  std::vector<std::optional<std::size_t>> deflection_, saturation_;
  std::vector<bool> was_saturated_;
  bool kinematic_rows_ = false;  ///< every column read is kinematic: kinematic_signal_row()
  double previous_t_ = kNaN;
  bool after_apogee_ = false;
  double highest_ = -std::numeric_limits<double>::infinity();
  double highest_time_ = kNaN;
};

/// Forwards every call to two sinks: the extrema and the in-memory recorder.
class TeeSink : public OutputSink {
 public:
  TeeSink(OutputSink& a, OutputSink& b) : a_(a), b_(b) {}
  void on_output(double t, std::span<const double> y) override {
    a_.on_output(t, y);
    b_.on_output(t, y);
  }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    a_.on_event(name, t, y);
    b_.on_event(name, t, y);
  }
  bool stop_requested() const override { return a_.stop_requested(); }

 private:
  OutputSink& a_;
  OutputSink& b_;
};

/// Keeps the rows and events in memory, as TrajectoryRecorder writes them
/// (a row at every event unless the last row has that time).
class MemoryRecorder : public OutputSink {
 public:
  MemoryRecorder(const RecordableSystem& system, RecordedTrajectory& out) : system_(system), out_(out) {
    out_.signals = system.signal_specs();
    for (const auto& s : out_.signals) width_ += s.columns;
    out_.state_names = system.layout().component_names();
    out_.state_units.clear();
    for (const auto& b : system.layout().blocks()) {
      for (std::size_t i = 0; i < b.size; ++i) out_.state_units.push_back(b.units);
    }
  }
  void on_output(double t, std::span<const double> y) override {
    const std::size_t at = out_.rows.size();
    out_.rows.resize(at + width_);
    system_.signal_row(t, y, std::span<double>(out_.rows.data() + at, width_));
    ++out_.row_count;
    last_t_ = t;
  }
  void on_event(const std::string& name, double t, std::span<const double> y) override {
    if (out_.row_count == 0 || t > last_t_) on_output(t, y);
    out_.events.push_back({name, t, std::vector<double>(y.begin(), y.end())});
  }

 private:
  const RecordableSystem& system_;
  RecordedTrajectory& out_;
  std::size_t width_ = 0;
  double last_t_ = 0.0;
};

}  // namespace

const std::vector<CampaignOutputSpec>& campaign_output_specs() {
  static const std::vector<CampaignOutputSpec> specs = {
      {"touchdown_time", "s", "time of the touchdown event"},
      {"touchdown_latitude", "rad", "geodetic latitude at touchdown"},
      {"touchdown_longitude", "rad", "longitude at touchdown"},
      {"touchdown_downrange", "m", "downrange at touchdown"},
      {"touchdown_crossrange", "m", "crossrange at touchdown"},
      {"apogee_altitude", "m", "geodetic altitude at the apogee event (else the highest output row)"},
      {"apogee_time", "s", "time of the apogee"},
      {"max_dynamic_pressure", "Pa", "max dynamic pressure"},
      {"max_q_alpha_ascent", "Pa rad", "max |q alpha| before apogee"},
      {"max_q_alpha_descent", "Pa rad", "max |q alpha| after apogee"},
      {"max_heat_flux", "W/m^2", "max stagnation-point heat flux"},
      {"max_heat_flux_ascent", "W/m^2", "max stagnation-point heat flux before apogee"},
      {"max_heat_flux_descent", "W/m^2", "max stagnation-point heat flux after apogee"},
      {"booster_impact_time", "s", "time of the booster_impact event"},
      {"booster_impact_latitude", "rad", "booster geodetic latitude at impact"},
      {"booster_impact_longitude", "rad", "booster longitude at impact"},
      {"booster_impact_downrange", "m", "booster downrange at impact"},
      {"end_time", "s", "time the run reached"},
      {"solver_steps", "1", "integrator steps"},
      {"solver_rhs_evaluations", "1", "right-hand side evaluations"},
  };
  return specs;
}

Campaign make_campaign(nlohmann::json config, std::string base_directory, DispersionSpec spec) {
  if (config.is_object()) config.erase("dispersion");
  // The campaign's solver settings: every run's, the nominal's and the file's
  // (attribute "solver"). A setting the solver refuses is the spec's error:
  // refused here, before any run (other config errors fail the runs, below).
  if (config.is_object() && !spec.solver.empty()) {
    config["solver"].merge_patch(spec.solver);
    try {
      static_cast<void>(parse_config(config, base_directory));
    } catch (const ConfigError& e) {
      if (e.path().rfind("/solver", 0) == 0) {
        throw ConfigError(e.path(), e.message() + " (set by the dispersion section's \"solver\")");
      }
    }
  }
  check_dispersion_paths(config, base_directory, spec);
  Campaign c{std::move(config), std::move(base_directory), std::move(spec), {}, campaign_output_specs()};
  try {
    const SimConfig nominal = parse_config(c.config, c.base_directory);
    const std::unique_ptr<RecordableSystem> system = make_system(nominal);
    std::vector<std::string> names;
    for (const SignalSpec& s : system->signal_specs()) {
      if (s.columns == 1) names.push_back(s.name);
    }
    const auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
    const bool point_mass = nominal.dynamics == Dynamics::kPointMass;
    const std::string prefix = point_mass ? "trim_" : "deflection_";
    for (const std::string& n : names) {
      if (n.rfind(prefix, 0) != 0) continue;
      const std::string surface = n.substr(prefix.size());
      c.surfaces.push_back({surface, n, has("saturated_" + surface) ? "saturated_" + surface : ""});
    }
  } catch (const std::exception&) {
    // The rows say why the runs fail.
  }
  for (const CampaignSurface& s : c.surfaces) {
    c.outputs.push_back({"max_deflection_" + s.name, "rad",
                         "max |deflection| of " + s.name + " (" + s.deflection_signal + ")"});
    c.outputs.push_back({"saturation_time_" + s.name, "s",
                         s.saturation_signal.empty()
                             ? "time in saturation of " + s.name + ": NaN, the system has no saturation signal"
                             : "time " + s.name + " is position or rate limited (" + s.saturation_signal + " > 0.5)"});
  }
  return c;
}

namespace {

CampaignRow run_case(const Campaign& c, std::optional<std::size_t> index, RecordedTrajectory* trajectory,
                     const std::atomic<int>* interrupt_signal) {
  const auto start = std::chrono::steady_clock::now();
  CampaignRow row;
  row.index = index.value_or(0);
  row.seed = index ? run_seed(c.spec.base_seed, *index) : 0;
  if (index) row.inputs = sample_run(c.spec, *index);
  row.outputs.assign(c.outputs.size(), kNaN);
  try {
    const nlohmann::json j = index ? apply_dispersion(c.config, c.base_directory, c.spec, row.inputs) : c.config;
    const SimConfig config = parse_config(j, c.base_directory);
    const std::unique_ptr<RecordableSystem> system = make_system(config);
    CampaignExtremaSink sink(*system, c.surfaces, interrupt_signal);
    std::optional<MemoryRecorder> recorder;
    std::optional<TeeSink> tee;
    if (trajectory != nullptr) {
      *trajectory = RecordedTrajectory{};
      trajectory->config = j;
      trajectory->integrator = to_string(config.solver.kind);
      trajectory->dynamics = config.dynamics == Dynamics::kPointMass ? "point_mass" : "six_dof";
      recorder.emplace(*system, *trajectory);
      tee.emplace(sink, *recorder);
    }
    OutputSink& used = tee ? static_cast<OutputSink&>(*tee) : sink;
    std::vector<double> y = system->initial_state();
    const auto integrator = make_integrator(config.solver);
    const RunResult r = integrator->integrate(*system, 0.0, y, config.stop.time_s, used);
    row.outputs = sink.outputs();
    row.outputs[kEndTime] = r.t_end;
    row.outputs[kSolverSteps] = static_cast<double>(r.stats.steps);
    row.outputs[kRhsEvaluations] = static_cast<double>(r.stats.rhs_evaluations);
    if (r.interrupted) {
      // Extrema of part of a flight would read as a result: a stopped run has none.
      row.outputs.assign(c.outputs.size(), kNaN);
      row.status = CampaignRunStatus::kNotRun;
      row.error = "interrupted at t = " + fmt::format("{:.3f}", r.t_end) + " s";
    } else if (r.success) {
      row.status = CampaignRunStatus::kComplete;
    } else {
      row.status = CampaignRunStatus::kFailed;
      row.error = r.message;
    }
  } catch (const std::exception& e) {
    row.status = CampaignRunStatus::kFailed;
    row.error = e.what();
  }
  row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace

const char* to_string(CampaignRunStatus status) {
  switch (status) {
    case CampaignRunStatus::kComplete:
      return "complete";
    case CampaignRunStatus::kFailed:
      return "failed";
    case CampaignRunStatus::kNotRun:
      break;
  }
  return "not run";
}

CampaignRunStatus parse_campaign_run_status(const std::string& text, const std::string& where) {
  for (const CampaignRunStatus s : {CampaignRunStatus::kNotRun, CampaignRunStatus::kComplete, CampaignRunStatus::kFailed}) {
    if (text == to_string(s)) return s;
  }
  throw std::runtime_error(where + ": run status '" + text + "', expected 'complete', 'failed' or 'not run'");
}

CampaignRow run_campaign_case(const Campaign& c, std::size_t index, const std::atomic<int>* interrupt_signal) {
  return run_case(c, index, nullptr, interrupt_signal);
}

CampaignRow run_campaign_case_recorded(const Campaign& c, std::optional<std::size_t> index,
                                       RecordedTrajectory& trajectory, const std::atomic<int>* interrupt_signal) {
  return run_case(c, index, &trajectory, interrupt_signal);
}

CampaignResult run_campaign(const Campaign& c, const CampaignOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = static_cast<std::size_t>(o.runs > 0 ? o.runs : c.spec.runs);
  CampaignResult result;
  result.rows.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    result.rows[k].index = k;
    result.rows[k].seed = run_seed(c.spec.base_seed, k);
    result.rows[k].inputs = sample_run(c.spec, k);
    result.rows[k].outputs.assign(c.outputs.size(), kNaN);
  }
  const bool pulled = static_cast<bool>(o.next_run);
  std::vector<std::size_t> todo = o.indices;
  if (todo.empty() && !pulled) {
    todo.resize(n);
    for (std::size_t k = 0; k < n; ++k) todo[k] = k;
  }
  for (const std::size_t k : todo) {
    if (k >= n) throw std::invalid_argument(fmt::format("run_campaign: run index {} of a campaign of {} runs", k, n));
  }
  const std::size_t count = pulled ? 0 : todo.size();
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int wanted = o.threads > 0 ? o.threads : std::max(1, hardware);
  const int threads = pulled ? std::max(1, wanted)
                             : std::max(1, std::min<int>(wanted, static_cast<int>(std::max<std::size_t>(count, 1))));
  result.threads = threads;

  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0, failed = 0;
  const auto stopping = [&] { return o.interrupt_signal != nullptr && o.interrupt_signal->load() != 0; };
  const auto worker = [&] {
    while (!stopping()) {
      std::size_t k = 0;
      if (pulled) {
        const std::optional<std::size_t> dealt = o.next_run();
        if (!dealt) return;
        k = *dealt;
        if (k >= n) throw std::invalid_argument(fmt::format("run_campaign: run index {} of a campaign of {} runs", k, n));
      } else {
        const std::size_t i = next.fetch_add(1);
        if (i >= count) return;
        k = todo[i];
      }
      CampaignRow row = run_campaign_case(c, k, o.interrupt_signal);
      const bool row_failed = row.status == CampaignRunStatus::kFailed;
      const bool row_stopped = row.status == CampaignRunStatus::kNotRun;
      result.rows[k] = std::move(row);  // each slot is written by one thread only
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (o.on_row) o.on_row(result.rows[k]);
      if (row_stopped) continue;
      ++done;
      if (row_failed) ++failed;
      if (o.progress) {
        o.progress({done, failed, count,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  result.failed = failed;
  result.interrupted = stopping();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// ---- Rows as bytes (MPI) --------------------------------------------------------

namespace {

class Packer {
 public:
  template <typename T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  void put(const std::vector<double>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    const char* p = reinterpret_cast<const char*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(double));
  }
  std::vector<char> bytes;
};

class Unpacker {
 public:
  Unpacker(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > size_ - at_) bad();
    std::string s(data_ + at_, static_cast<std::size_t>(n));
    at_ += static_cast<std::size_t>(n);
    return s;
  }
  std::vector<double> get_doubles() {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - at_) / sizeof(double)) bad();
    std::vector<double> v(static_cast<std::size_t>(n));
    take(v.data(), v.size() * sizeof(double));
    return v;
  }
  void finish() const {
    if (at_ != size_) bad();
  }

 private:
  void take(void* out, std::size_t n) {
    if (n > size_ - at_) bad();
    std::memcpy(out, data_ + at_, n);
    at_ += n;
  }
  [[noreturn]] void bad() const {
    throw std::runtime_error(fmt::format("campaign row message of {} bytes is malformed or truncated", size_));
  }
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<char> pack_campaign_row(const CampaignRow& r) {
  Packer p;
  p.put(static_cast<std::uint64_t>(r.index));
  p.put(r.seed);
  p.put(std::string(to_string(r.status)));
  p.put(r.error);
  p.put(r.inputs);
  p.put(r.outputs);
  p.put(r.wall_time_s);
  return std::move(p.bytes);
}

CampaignRow unpack_campaign_row(const char* data, std::size_t size) {
  Unpacker u(data, size);
  CampaignRow r;
  r.index = static_cast<std::size_t>(u.get<std::uint64_t>());
  r.seed = u.get<std::uint64_t>();
  r.status = parse_campaign_run_status(u.get_string(), "campaign row message");
  r.error = u.get_string();
  r.inputs = u.get_doubles();
  r.outputs = u.get_doubles();
  r.wall_time_s = u.get<double>();
  u.finish();
  return r;
}

// ---- Kept runs -------------------------------------------------------------------

std::vector<std::size_t> choose_kept_runs(const Campaign&, const std::vector<CampaignRow>& rows, std::size_t n) {
  std::vector<std::size_t> complete;
  std::vector<std::array<double, 2>> points;
  for (const CampaignRow& r : rows) {
    if (r.status != CampaignRunStatus::kComplete) continue;
    complete.push_back(r.index);
    const double x = r.outputs.size() > kTouchdownCrossrange ? r.outputs[kTouchdownDownrange] : kNaN;
    const double y = r.outputs.size() > kTouchdownCrossrange ? r.outputs[kTouchdownCrossrange] : kNaN;
    if (std::isfinite(x) && std::isfinite(y)) points.push_back({x, y});
  }
  std::vector<std::size_t> chosen;
  if (n == 0) return chosen;
  double mx = 0.0, my = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  const double m = static_cast<double>(points.size());
  for (const auto& p : points) {
    mx += p[0] / m;
    my += p[1] / m;
  }
  for (const auto& p : points) {
    sxx += (p[0] - mx) * (p[0] - mx) / (m - 1.0);
    syy += (p[1] - my) * (p[1] - my) / (m - 1.0);
    sxy += (p[0] - mx) * (p[1] - my) / (m - 1.0);
  }
  const double det = sxx * syy - sxy * sxy;
  // Singular: the points lie on a line (or a point), relative to their spread.
  const bool usable = points.size() >= 3 && det > 1e-12 * std::max(sxx * syy, 1e-300);
  if (!usable) {
    for (std::size_t i = 0; i < complete.size() && chosen.size() < n; ++i) chosen.push_back(complete[i]);
    return chosen;
  }
  std::vector<std::pair<double, std::size_t>> distance;
  for (const CampaignRow& r : rows) {
    if (r.status != CampaignRunStatus::kComplete) continue;
    const double x = r.outputs[kTouchdownDownrange] - mx, y = r.outputs[kTouchdownCrossrange] - my;
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    const double d2 = (syy * x * x - 2.0 * sxy * x * y + sxx * y * y) / det;
    distance.emplace_back(d2, r.index);
  }
  std::stable_sort(distance.begin(), distance.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  for (std::size_t i = 0; i < distance.size() && chosen.size() < n; ++i) chosen.push_back(distance[i].second);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace rlvsim
