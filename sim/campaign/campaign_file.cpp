#include "sim/campaign/campaign_file.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "io/campaign_reader.h"
#include "sim/config/sim_config.h"

namespace rlvsim {

namespace {

/// The first JSON pointer at which two documents differ, with both values.
std::string first_difference(const nlohmann::json& file, const nlohmann::json& now) {
  const nlohmann::json patch = nlohmann::json::diff(file, now);
  if (patch.empty()) return "";
  const nlohmann::json& op = patch.front();
  const std::string path = op.value("path", "");
  const nlohmann::json::json_pointer pointer(path);
  const auto shown = [&](const nlohmann::json& doc) {
    if (!doc.contains(pointer)) return std::string("absent");
    std::string s = doc.at(pointer).dump();
    return s.size() > 80 ? s.substr(0, 77) + "..." : s;
  };
  return fmt::format("{} (file: {}, now: {})", path.empty() ? "/" : path, shown(file), shown(now));
}

std::vector<CampaignFileColumn> columns_of(const Campaign& c) {
  std::vector<CampaignFileColumn> columns;
  for (const CampaignOutputSpec& o : c.outputs) columns.push_back({o.name, o.units, o.description});
  return columns;
}

/// What the file holds before any run: the campaign's attributes, seeds and samples.
CampaignFileLayout layout_of(const Campaign& c, std::size_t n, const nlohmann::json& limits) {
  CampaignFileLayout l;
  l.campaign_json = c.spec.source.dump(2);
  l.config_json = c.config.dump(2);
  l.integrator = "unknown";
  l.dynamics = "unknown";
  try {
    const SimConfig nominal = parse_config(c.config, c.base_directory);
    l.integrator = to_string(nominal.solver.kind);
    l.dynamics = nominal.dynamics == Dynamics::kPointMass ? "point_mass" : "six_dof";
  } catch (const std::exception&) {
    // the rows say why the runs failed
  }
  l.solver_json = c.config.contains("solver") ? c.config.at("solver").dump() : "{}";
  l.limits_json = limits.is_null() ? "[]" : limits.dump();
  l.base_seed = c.spec.base_seed;
  l.runs = n;
  const std::size_t p = c.spec.parameters.size();
  l.seeds.resize(n);
  l.inputs.resize(n * p);
  for (std::size_t k = 0; k < n; ++k) {
    l.seeds[k] = run_seed(c.spec.base_seed, k);
    const std::vector<double> s = sample_run(c.spec, k);
    for (std::size_t i = 0; i < p; ++i) l.inputs[k * p + i] = s[i];
  }
  for (const DispersionParameter& q : c.spec.parameters) {
    l.parameter_paths.push_back(q.path);
    l.parameter_modes.push_back(to_string(q.mode));
    l.parameter_distributions.push_back(to_string(q.distribution));
  }
  l.outputs = columns_of(c);
  return l;
}

/// Throws CampaignMismatch saying what differs if the file at `path` is not this campaign's.
void check_same_campaign(const std::string& path, const Campaign& c, std::size_t n) {
  const std::string what = "cannot resume '" + path + "': ";
  if (!std::filesystem::exists(path)) throw CampaignMismatch(what + "no such file (run without --resume to start it)");
  std::optional<CampaignReader> opened;
  try {
    opened.emplace(path);  // says why: not HDF5, not a campaign, locked by a running campaign
  } catch (const std::exception& e) {
    throw CampaignMismatch(what + e.what());
  }
  const CampaignReader& r = *opened;
  const auto differs = [&](const std::string& key, const nlohmann::json& now, const std::string& label) {
    const auto text = r.attribute_string(key);
    if (!text) throw CampaignMismatch(what + "the file has no " + key + " attribute");
    nlohmann::json in_file;
    try {
      in_file = nlohmann::json::parse(*text);
    } catch (const std::exception& e) {
      throw CampaignMismatch(what + "its " + key + " attribute is not JSON: " + e.what());
    }
    const std::string d = first_difference(in_file, now);
    if (!d.empty()) {
      throw CampaignMismatch(what + "its " + label + " differs from this campaign's, first at " + d +
                             "; give the same config, --dispersion and --dynamics as the run that wrote it");
    }
  };
  differs("config", c.config, "mission config");
  differs("campaign", c.spec.source, "dispersion spec");
  const auto seed = r.attribute_double("base_seed");
  const auto file_seed = r.attribute_uint64("base_seed");
  if (!seed || !file_seed) throw CampaignMismatch(what + "the file has no base_seed attribute");
  if (*file_seed != c.spec.base_seed) {
    throw CampaignMismatch(fmt::format("{}its base seed is {}, this campaign's is {}", what, *file_seed,
                                       c.spec.base_seed));
  }
  if (r.runs() != n) {
    throw CampaignMismatch(fmt::format("{}it has {} runs, this campaign {} (-n must be the same)", what, r.runs(), n));
  }
  const std::vector<std::string> names = r.run_datasets();
  for (const CampaignOutputSpec& o : c.outputs) {
    if (std::find(names.begin(), names.end(), o.name) == names.end()) {
      throw CampaignMismatch(what + "it has no output " + o.name + " (written by another rlvsim version?)");
    }
  }
  if (r.doubles("inputs").size() != n * c.spec.parameters.size()) {
    throw CampaignMismatch(what + "its /runs/inputs does not have one column per dispersed parameter");
  }
}

}  // namespace

CampaignFile CampaignFile::create(const std::string& path, const Campaign& c, std::size_t n,
                                  const nlohmann::json& limits) {
  return CampaignFile(CampaignFileWriter::create(path, layout_of(c, n, limits)));
}

CampaignFile CampaignFile::open_for_resume(const std::string& path, const Campaign& c, std::size_t n,
                                           const nlohmann::json& limits) {
  check_same_campaign(path, c, n);
  std::optional<std::string> limits_json;
  if (!limits.is_null()) limits_json = limits.dump();
  return CampaignFile(CampaignFileWriter::resume(path, columns_of(c), c.spec.parameters.size(), n, limits_json));
}

std::vector<CampaignRow> CampaignFile::read_rows() const {
  std::vector<CampaignRow> rows;
  for (CampaignFileRow& stored : writer_.read_rows()) {
    CampaignRow& r = rows.emplace_back();
    r.index = stored.index;
    r.seed = stored.seed;
    r.inputs = std::move(stored.inputs);
    r.status = parse_campaign_run_status(stored.status, fmt::format("campaign file '{}', /runs/status[{}]", path(),
                                                                    stored.index));
    r.error = std::move(stored.error);
    r.outputs = std::move(stored.outputs);
    r.wall_time_s = stored.wall_time_s;
  }
  return rows;
}

void CampaignFile::write_row(const CampaignRow& row) {
  writer_.write_row({row.index, row.seed, row.inputs, to_string(row.status), row.error, row.outputs, row.wall_time_s});
}

void CampaignFile::write_trajectory(const std::string& name, const RecordedTrajectory& trajectory,
                                    const CampaignRow& row) {
  KeptRunAttributes a;
  a.status = row.status == CampaignRunStatus::kFailed ? "failed: " + row.error : std::string(to_string(row.status));
  a.campaign_index = name == "nominal" ? -1L : static_cast<long>(row.index);
  a.seed = row.seed;
  writer_.write_trajectory(name, trajectory, a);
}

void write_campaign_file(const std::string& path, const Campaign& c, const CampaignResult& result,
                         const nlohmann::json& limits) {
  CampaignFile f = CampaignFile::create(path, c, result.rows.size(), limits);
  for (const CampaignRow& r : result.rows) f.write_row(r);
  f.end_session({result.interrupted ? "interrupted" : "complete", result.threads, 1, result.wall_time_s});
  f.close();
}

}  // namespace rlvsim
