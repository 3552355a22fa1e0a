#include "sim/campaign.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "io/config_reader.h"
#include "io/hdf5_handles.h"
#include "rlvsim/version.h"
#include "sim/job.h"
#include "sim/sim_config.h"
#include "solvers/integrator.h"

namespace rlvsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Output indices (campaign_output_specs() order).
enum Output : std::size_t {
  kTouchdownTime, kTouchdownLatitude, kTouchdownLongitude, kTouchdownDownrange, kTouchdownCrossrange,
  kApogeeAltitude, kApogeeTime, kMaxDynamicPressure, kMaxQAlphaAscent, kMaxQAlphaDescent, kMaxHeatFlux,
  kBoosterImpactTime, kBoosterImpactLatitude, kBoosterImpactLongitude, kBoosterImpactDownrange,
  kEndTime, kSolverSteps, kRhsEvaluations, kOutputCount
};

/// Records the extrema of a run (file comment of campaign.h); writes nothing.
class CampaignExtremaSink : public OutputSink {
 public:
  CampaignExtremaSink(const RecordableSystem& system, const std::atomic<int>* interrupt_signal)
      : system_(system), interrupt_signal_(interrupt_signal), outputs_(kOutputCount, kNaN) {
    std::size_t offset = 0;
    for (const SignalSpec& s : system.signal_specs()) {
      if (s.columns == 1) columns_.emplace_back(s.name, offset);
      offset += s.columns;
    }
    row_.resize(offset);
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
  }

  void on_output(double t, std::span<const double> y) override {
    system_.signal_row(t, y, row_);
    update_maxima(t);
  }

  void on_event(const std::string& name, double t, std::span<const double> y) override {
    system_.signal_row(t, y, row_);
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
    if (heat_flux_) keep_max(outputs_[kMaxHeatFlux], row_[*heat_flux_]);
  }

  const RecordableSystem& system_;
  const std::atomic<int>* interrupt_signal_;
  std::vector<std::pair<std::string, std::size_t>> columns_;
  std::vector<double> row_;
  std::vector<double> outputs_;
  std::optional<std::size_t> altitude_, latitude_, longitude_, downrange_, crossrange_, qbar_, q_alpha_, heat_flux_,
      booster_latitude_, booster_longitude_, booster_downrange_;
  bool after_apogee_ = false;
  double highest_ = -std::numeric_limits<double>::infinity();
  double highest_time_ = kNaN;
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
  check_dispersion_paths(config, base_directory, spec);
  return Campaign{std::move(config), std::move(base_directory), std::move(spec)};
}

CampaignRow run_campaign_case(const Campaign& c, std::size_t index, const std::atomic<int>* interrupt_signal) {
  const auto start = std::chrono::steady_clock::now();
  CampaignRow row;
  row.index = index;
  row.seed = run_seed(c.spec.base_seed, index);
  row.inputs = sample_run(c.spec, index);
  row.outputs.assign(kOutputCount, kNaN);
  try {
    const nlohmann::json j = apply_dispersion(c.config, c.base_directory, c.spec, row.inputs);
    const SimConfig config = parse_config(j, c.base_directory);
    const std::unique_ptr<RecordableSystem> system = make_system(config);
    CampaignExtremaSink sink(*system, interrupt_signal);
    std::vector<double> y = system->initial_state();
    const auto integrator = make_integrator(config.solver);
    const RunResult r = integrator->integrate(*system, 0.0, y, config.stop.time_s, sink);
    row.outputs = sink.outputs();
    row.outputs[kEndTime] = r.t_end;
    row.outputs[kSolverSteps] = static_cast<double>(r.stats.steps);
    row.outputs[kRhsEvaluations] = static_cast<double>(r.stats.rhs_evaluations);
    if (r.interrupted) {
      // Extrema of part of a flight would read as a result: a stopped run has none.
      row.outputs.assign(kOutputCount, kNaN);
      row.status = "not run";
      row.error = "interrupted at t = " + fmt::format("{:.3f}", r.t_end) + " s";
    } else if (r.success) {
      row.status = "complete";
    } else {
      row.status = "failed";
      row.error = r.message;
    }
  } catch (const std::exception& e) {
    row.status = "failed";
    row.error = e.what();
  }
  row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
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
    result.rows[k].outputs.assign(kOutputCount, kNaN);
  }
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int threads = std::max(1, std::min<int>(o.threads > 0 ? o.threads : std::max(1, hardware),
                                                static_cast<int>(std::max<std::size_t>(n, 1))));
  result.threads = threads;

  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0, failed = 0;
  const auto stopping = [&] { return o.interrupt_signal != nullptr && o.interrupt_signal->load() != 0; };
  const auto worker = [&] {
    while (!stopping()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= n) return;
      CampaignRow row = run_campaign_case(c, k, o.interrupt_signal);
      const bool row_failed = row.status == "failed";
      result.rows[k] = std::move(row);  // each slot is written by one thread only
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (row_failed) ++failed;
      if (o.progress) {
        o.progress({done, failed, n,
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

// ---- HDF5 ---------------------------------------------------------------------

namespace {

class CampaignFileWriter {
 public:
  explicit CampaignFileWriter(const std::string& path) : path_(path) {
    silence_hdf5_error_printing();
    file_ = FileHandle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!file_.valid()) fail("create the file", path);
    runs_ = GroupHandle(H5Gcreate2(file_.get(), "runs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!runs_.valid()) fail("create group", "/runs");
  }

  void root_string(const std::string& key, const std::string& value) { string_attribute(file_.get(), "/", key, {value}, true); }
  template <typename T>
  void root_number(const std::string& key, T value, hid_t type) {
    DataspaceHandle space(H5Screate(H5S_SCALAR));
    AttributeHandle a(H5Acreate2(file_.get(), key.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    if (!a.valid() || H5Awrite(a.get(), type, &value) < 0) fail("write attribute " + key, "/");
  }

  /// Dataset /runs/<name> of shape (rows) or (rows, columns).
  DatasetHandle dataset(const std::string& name, hid_t type, const void* data, hsize_t rows, hsize_t columns = 0) {
    const hsize_t dims[2] = {rows, columns};
    DataspaceHandle space(H5Screate_simple(columns == 0 ? 1 : 2, dims, nullptr));
    DatasetHandle d(H5Dcreate2(runs_.get(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!d.valid()) fail("create dataset", "/runs/" + name);
    if (rows > 0 && H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      fail("write dataset", "/runs/" + name);
    }
    return d;
  }

  void strings(const std::string& name, const std::vector<std::string>& values) {
    DatatypeHandle type = string_type();
    std::vector<const char*> p;
    for (const auto& v : values) p.push_back(v.c_str());
    dataset(name, type.get(), p.data(), values.size());
  }

  void string_attribute(hid_t object, const std::string& object_name, const std::string& key,
                        const std::vector<std::string>& values, bool scalar = false) {
    DatatypeHandle type = string_type();
    const hsize_t n = values.size();
    DataspaceHandle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
    AttributeHandle a(H5Acreate2(object, key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    std::vector<const char*> p;
    for (const auto& v : values) p.push_back(v.c_str());
    if (!a.valid() || H5Awrite(a.get(), type.get(), p.data()) < 0) fail("write attribute " + key, object_name);
  }

  void close() {
    runs_.close();
    if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0 || file_.close() < 0) fail("close", path_);
  }

 private:
  DatatypeHandle string_type() {
    DatatypeHandle type(H5Tcopy(H5T_C_S1));
    if (!type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
      fail("make the string type", "/");
    }
    return type;
  }
  [[noreturn]] void fail(const std::string& operation, const std::string& object) const {
    const std::string reason = hdf5_error_reason();
    throw std::runtime_error(fmt::format("campaign file '{}': cannot {} ({}){}{}", path_, operation, object,
                                         reason.empty() ? "" : ": " + reason, hdf5_lock_hint(reason)));
  }

  std::string path_;
  FileHandle file_;
  GroupHandle runs_;
};

}  // namespace

void write_campaign_file(const std::string& path, const Campaign& c, const CampaignResult& result) {
  CampaignFileWriter w(path);
  w.root_string("rlvsim_file_format", "rlvsim campaign v1");
  w.root_string("campaign", c.spec.source.dump(2));
  w.root_string("config", c.config.dump(2));
  w.root_string("rlvsim_version", kGitDescribe);
  std::string integrator = "unknown", dynamics = "unknown";
  try {
    const SimConfig nominal = parse_config(c.config, c.base_directory);
    integrator = to_string(nominal.solver.kind);
    dynamics = nominal.dynamics == Dynamics::kPointMass ? "point_mass" : "six_dof";
  } catch (const std::exception&) {
    // the rows say why the runs failed
  }
  w.root_string("integrator", integrator);
  w.root_string("dynamics", dynamics);
  w.root_string("solver", c.config.contains("solver") ? c.config.at("solver").dump() : "{}");
  w.root_number("base_seed", c.spec.base_seed, H5T_NATIVE_UINT64);
  w.root_number("runs", static_cast<long>(result.rows.size()), H5T_NATIVE_LONG);
  w.root_number("threads", static_cast<long>(result.threads), H5T_NATIVE_LONG);
  w.root_number("wall_time_s", result.wall_time_s, H5T_NATIVE_DOUBLE);

  const std::size_t n = result.rows.size(), p = c.spec.parameters.size();
  std::vector<long> index(n);
  std::vector<std::uint64_t> seed(n);
  std::vector<double> inputs(n * p), wall(n);
  std::vector<std::string> status(n), error(n);
  for (std::size_t k = 0; k < n; ++k) {
    const CampaignRow& r = result.rows[k];
    index[k] = static_cast<long>(r.index);
    seed[k] = r.seed;
    for (std::size_t i = 0; i < p; ++i) inputs[k * p + i] = i < r.inputs.size() ? r.inputs[i] : kNaN;
    status[k] = r.status;
    error[k] = r.error;
    wall[k] = r.wall_time_s;
  }
  w.dataset("index", H5T_NATIVE_LONG, index.data(), n);
  w.dataset("seed", H5T_NATIVE_UINT64, seed.data(), n);
  {
    DatasetHandle d = w.dataset("inputs", H5T_NATIVE_DOUBLE, inputs.data(), n, p);
    std::vector<std::string> paths, modes, distributions;
    for (const auto& q : c.spec.parameters) {
      paths.push_back(q.path);
      modes.push_back(to_string(q.mode));
      distributions.push_back(to_string(q.distribution));
    }
    w.string_attribute(d.get(), "/runs/inputs", "paths", paths);
    w.string_attribute(d.get(), "/runs/inputs", "modes", modes);
    w.string_attribute(d.get(), "/runs/inputs", "distributions", distributions);
  }
  w.strings("status", status);
  w.strings("error", error);
  const auto& specs = campaign_output_specs();
  for (std::size_t j = 0; j < specs.size(); ++j) {
    std::vector<double> column(n);
    for (std::size_t k = 0; k < n; ++k) column[k] = result.rows[k].outputs.size() > j ? result.rows[k].outputs[j] : kNaN;
    DatasetHandle d = w.dataset(specs[j].name, H5T_NATIVE_DOUBLE, column.data(), n);
    w.string_attribute(d.get(), "/runs/" + specs[j].name, "units", {specs[j].units}, true);
    w.string_attribute(d.get(), "/runs/" + specs[j].name, "description", {specs[j].description}, true);
  }
  {
    DatasetHandle d = w.dataset("wall_time_s", H5T_NATIVE_DOUBLE, wall.data(), n);
    w.string_attribute(d.get(), "/runs/wall_time_s", "units", {"s"}, true);
  }
  w.close();
}

}  // namespace rlvsim
