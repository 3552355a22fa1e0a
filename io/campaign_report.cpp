#include "io/campaign_report.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "io/campaign_reader.h"
#include "io/config_reader.h"

namespace rlvsim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// WGS-84 (NIMA TR8350.2): semi-major axis [m] and flattening.
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;

std::string number(double v) {
  if (std::isnan(v)) return "-";
  const double a = std::abs(v);
  if (a != 0.0 && (a >= 1e7 || a < 1e-3)) return fmt::format("{:.4e}", v);
  return fmt::format("{:.6g}", v);
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void wgs84_east_north(double lat0, double lon0, double lat, double lon, double& east, double& north) {
  const double e2 = kWgs84F * (2.0 - kWgs84F);
  const double s = std::sin(lat0);
  const double w = std::sqrt(1.0 - e2 * s * s);
  const double n = kWgs84A / w;                       // prime-vertical radius
  const double m = kWgs84A * (1.0 - e2) / (w * w * w);  // meridian radius
  double dlon = lon - lon0;
  dlon = std::remainder(dlon, 2.0 * kPi);
  east = dlon * n * std::cos(lat0);
  north = (lat - lat0) * m;
}

std::vector<CampaignLimit> parse_campaign_limits(const nlohmann::json& limits, const std::string& path,
                                                 const std::vector<std::string>& output_names) {
  std::vector<CampaignLimit> out;
  if (limits.is_null()) return out;
  if (!limits.is_array()) throw ConfigError(path, "must be a list of {output, max and/or min, description}");
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const std::string at = fmt::format("{}/{}", path, i);
    const nlohmann::json& l = limits[i];
    if (!l.is_object()) throw ConfigError(at, "must be an object {output, max and/or min, description}");
    for (const auto& [key, value] : l.items()) {
      if (key != "output" && key != "min" && key != "max" && key != "description") {
        throw ConfigError(at + "/" + key, "unknown key (expected output, min, max, description)");
      }
    }
    CampaignLimit limit;
    if (!l.contains("output") || !l.at("output").is_string()) {
      throw ConfigError(at + "/output", "missing: the name of a campaign output (e.g. max_dynamic_pressure)");
    }
    limit.output = l.at("output").get<std::string>();
    if (!output_names.empty() && std::find(output_names.begin(), output_names.end(), limit.output) == output_names.end()) {
      std::string list;
      for (const auto& n : output_names) list += (list.empty() ? "" : ", ") + n;
      throw ConfigError(at + "/output", "'" + limit.output + "' is not a campaign output (outputs: " + list + ")");
    }
    for (const char* key : {"min", "max"}) {
      if (!l.contains(key)) continue;
      if (!l.at(key).is_number() || !std::isfinite(l.at(key).get<double>())) {
        throw ConfigError(at + "/" + key, "must be a finite number in the output's units");
      }
      (std::string(key) == "min" ? limit.min : limit.max) = l.at(key).get<double>();
    }
    if (!limit.min && !limit.max) throw ConfigError(at, "needs max, min or both");
    if (limit.min && limit.max && !(*limit.min < *limit.max)) throw ConfigError(at + "/max", "must be above min");
    if (l.contains("description")) {
      if (!l.at("description").is_string()) throw ConfigError(at + "/description", "must be a string");
      limit.description = l.at("description").get<std::string>();
    }
    out.push_back(limit);
  }
  return out;
}

namespace {

FootprintEllipse footprint(const std::string& name, const std::vector<double>& lat, const std::vector<double>& lon,
                           const std::vector<double>* downrange, const std::vector<double>* crossrange) {
  FootprintEllipse f;
  f.name = name;
  if (downrange != nullptr && crossrange != nullptr) f.range = covariance_ellipse(*downrange, *crossrange);
  double slat = 0.0, clon = 0.0, slon = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    if (!std::isfinite(lat[i]) || !std::isfinite(lon[i])) continue;
    slat += lat[i];
    clon += std::cos(lon[i]);
    slon += std::sin(lon[i]);
    ++n;
  }
  if (n == 0) return f;
  f.lat0_rad = slat / static_cast<double>(n);
  f.lon0_rad = std::atan2(slon, clon);
  std::vector<double> east(lat.size()), north(lat.size());
  for (std::size_t i = 0; i < lat.size(); ++i) {
    if (!std::isfinite(lat[i]) || !std::isfinite(lon[i])) {
      east[i] = north[i] = std::nan("");
      continue;
    }
    wgs84_east_north(f.lat0_rad, f.lon0_rad, lat[i], lon[i], east[i], north[i]);
  }
  f.east_north = covariance_ellipse(east, north);
  // angle_rad is from +x (east) towards +y (north); the azimuth is from north towards east.
  double az = kPi / 2.0 - f.east_north.angle_rad;
  az = std::fmod(az + 2.0 * kPi, kPi);
  f.major_azimuth_rad = az;
  return f;
}

/// Every dispersed parameter's samples, over all the runs.
std::vector<CampaignInputStatistics> read_inputs(const CampaignReader& r, std::size_t runs) {
  std::vector<CampaignInputStatistics> out;
  const std::vector<std::string> paths = r.dataset_attribute_strings("inputs", "paths");
  const std::vector<std::string> distributions = r.dataset_attribute_strings("inputs", "distributions");
  const std::vector<std::string> modes = r.dataset_attribute_strings("inputs", "modes");
  const std::vector<double> inputs = r.doubles("inputs");
  const std::size_t p = paths.size();
  for (std::size_t i = 0; i < p; ++i) {
    std::vector<double> column(runs);
    for (std::size_t k = 0; k < runs; ++k) column[k] = inputs[k * p + i];
    out.push_back({paths[i], i < distributions.size() ? distributions[i] : "", i < modes.size() ? modes[i] : "",
                   describe_sample(column)});
  }
  return out;
}

/// The file's limits checked on the complete runs' outputs (`column`: an output's values, nullopt if none).
template <typename Column>
std::vector<LimitBreach> check_limits(const CampaignReader& r, const Column& column) {
  const std::string& h5_path = r.path();
  std::vector<LimitBreach> breaches;
  // Limits.
  std::vector<CampaignLimit> limits;
  if (const auto text = r.attribute_string("limits")) {
    try {
      limits = parse_campaign_limits(nlohmann::json::parse(*text), "/limits");
    } catch (const std::exception& e) {
      throw std::runtime_error("campaign file '" + h5_path + "': its limits attribute is not valid: " + e.what());
    }
  }
  for (const CampaignLimit& limit : limits) {
    LimitBreach b;
    b.limit = limit;
    const auto values = column(limit.output);
    if (!values) {
      throw std::runtime_error("campaign file '" + h5_path + "': limit on '" + limit.output +
                               "', which is not an output of the file");
    }
    for (std::size_t k = 0; k < values->size(); ++k) {
      const double v = (*values)[k];
      if (!std::isfinite(v)) continue;
      ++b.checked;
      if ((limit.max && v > *limit.max) || (limit.min && v < *limit.min)) b.runs.emplace_back(k, v);
    }
    breaches.push_back(b);
  }
  return breaches;
}

}  // namespace

CampaignReport build_campaign_report(const std::string& h5_path) {
  const CampaignReader r(h5_path);
  CampaignReport rep;
  rep.file = h5_path;
  rep.runs = r.runs();
  rep.status = r.attribute_string("campaign_status").value_or("unknown");
  rep.dynamics = r.attribute_string("dynamics").value_or("unknown");
  rep.version = r.attribute_string("rlvsim_version").value_or("unknown");
  rep.wall_time_s = r.attribute_double("wall_time_s").value_or(0.0);
  rep.sessions = static_cast<long>(r.attribute_double("sessions").value_or(0.0));
  rep.ranks = static_cast<long>(r.attribute_double("ranks").value_or(0.0));
  rep.threads = static_cast<long>(r.attribute_double("threads").value_or(0.0));
  if (const auto seed = r.attribute_uint64("base_seed")) rep.base_seed = *seed;
  rep.trajectories = r.trajectories();
  const std::vector<std::string> status = r.strings("status");
  const std::vector<std::string> error = r.strings("error");
  std::vector<bool> complete(status.size());
  for (std::size_t k = 0; k < status.size(); ++k) {
    complete[k] = status[k] == "complete";
    if (complete[k]) {
      ++rep.complete;
    } else if (status[k] == "failed") {
      ++rep.failed;
      rep.failures.emplace_back(k, error[k]);
    } else {
      ++rep.not_run;
    }
  }
  const auto only_complete = [&](std::vector<double> v) {
    for (std::size_t k = 0; k < v.size() && k < complete.size(); ++k) {
      if (!complete[k]) v[k] = std::nan("");
    }
    return v;
  };

  rep.inputs = read_inputs(r, rep.runs);

  // Outputs: every float dataset under /runs but the bookkeeping ones.
  const std::set<std::string> skip = {"index", "seed", "inputs", "status", "error", "wall_time_s"};
  std::vector<std::string> output_names;
  for (const std::string& name : r.run_datasets()) {
    if (skip.count(name)) continue;
    output_names.push_back(name);
    rep.outputs.push_back({name, r.dataset_attribute(name, "units"), r.dataset_attribute(name, "description"),
                           describe_sample(only_complete(r.doubles(name)))});
  }
  const auto column = [&](const std::string& name) -> std::optional<std::vector<double>> {
    if (std::find(output_names.begin(), output_names.end(), name) == output_names.end()) return std::nullopt;
    return only_complete(r.doubles(name));
  };

  // Footprints.
  if (auto lat = column("touchdown_latitude"), lon = column("touchdown_longitude"); lat && lon) {
    const auto dr = column("touchdown_downrange"), cr = column("touchdown_crossrange");
    rep.footprints.push_back(footprint("touch-down", *lat, *lon, dr ? &*dr : nullptr, cr ? &*cr : nullptr));
  }
  if (auto lat = column("booster_impact_latitude"), lon = column("booster_impact_longitude"); lat && lon) {
    rep.footprints.push_back(footprint("booster impact", *lat, *lon, nullptr, nullptr));
  }

  rep.limits = check_limits(r, column);
  return rep;
}

namespace {

std::string limit_text(const CampaignLimit& l) {
  if (l.min && l.max) return fmt::format("{} .. {}", number(*l.min), number(*l.max));
  if (l.max) return "<= " + number(*l.max);
  return ">= " + number(*l.min);
}

std::string runs_list(const LimitBreach& b) {
  std::string s;
  for (std::size_t i = 0; i < b.runs.size() && i < CampaignReport::kListed; ++i) {
    s += fmt::format("{}{} ({})", i == 0 ? "" : ", ", b.runs[i].first, number(b.runs[i].second));
  }
  if (b.runs.size() > CampaignReport::kListed) s += fmt::format(", ... ({} more)", b.runs.size() - CampaignReport::kListed);
  return s;
}

std::vector<std::string> footprint_lines(const FootprintEllipse& f) {
  std::vector<std::string> lines;
  const double deg = 180.0 / kPi;
  if (f.range.valid) {
    const auto& e = f.range;
    lines.push_back(fmt::format(
        "downrange/crossrange: mean ({:.1f}, {:.1f}) m; sigma {:.1f} m, {:.1f} m; correlation {:.3f}", e.mean_x,
        e.mean_y, std::sqrt(e.cxx), std::sqrt(e.cyy), e.cxy / std::sqrt(e.cxx * e.cyy)));
    lines.push_back(fmt::format(
        "  3-sigma ellipse: semi-axes {:.1f} m x {:.1f} m, major axis {:.2f} deg from downrange towards crossrange; "
        "{} of {} runs inside",
        e.semi_major, e.semi_minor, e.angle_rad * deg, e.inside, e.count));
  }
  if (f.east_north.valid) {
    const auto& e = f.east_north;
    lines.push_back(fmt::format("east/north about lat {:.5f} deg, lon {:.5f} deg: sigma east {:.1f} m, north {:.1f} m, "
                                "correlation {:.3f}",
                                f.lat0_rad * deg, f.lon0_rad * deg, std::sqrt(e.cxx), std::sqrt(e.cyy),
                                e.cxy / std::sqrt(e.cxx * e.cyy)));
    lines.push_back(fmt::format("  3-sigma ellipse: semi-axes {:.1f} m x {:.1f} m, major axis at azimuth {:.2f} deg; "
                                "{} of {} runs inside",
                                e.semi_major, e.semi_minor, f.major_azimuth_rad * deg, e.inside, e.count));
  } else if (f.east_north.count > 0) {
    lines.push_back(fmt::format("{} points: too few (or collinear) for an ellipse", f.east_north.count));
  }
  return lines;
}

}  // namespace

std::string format_campaign_report_text(const CampaignReport& r) {
  std::string s;
  s += fmt::format("campaign {} ({}, {})\n", r.file, r.dynamics, r.version);
  s += fmt::format("status {}: {} runs, {} complete, {} failed, {} not run; base seed {}; {:.1f} s wall in {} session(s)\n",
                   r.status, r.runs, r.complete, r.failed, r.not_run, r.base_seed, r.wall_time_s, r.sessions);
  if (r.status != "complete") {
    s += r.status == "running" ? "(a campaign still running, or killed: `rlvsim montecarlo ... --resume` completes it)\n"
                               : "(`rlvsim montecarlo ... --resume` completes it)\n";
  }
  if (!r.inputs.empty()) {
    s += "\ndispersed inputs (all runs): sample mean, std\n";
    for (const auto& i : r.inputs) {
      s += fmt::format("  {:<55} {:<16} {:>12} {:>12}\n", i.path, i.distribution + " " + i.mode, number(i.stats.mean),
                       number(i.stats.std_dev));
    }
  }
  s += "\noutputs of the complete runs (percentiles: linear interpolation, Hyndman-Fan 7)\n";
  s += fmt::format("  {:<34} {:>7} {:>5} {:>12} {:>11} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "output", "units", "n", "mean",
                   "std", "min", "0.13 %", "50 %", "99.87 %", "max");
  for (const auto& o : r.outputs) {
    const auto& t = o.stats;
    s += fmt::format("  {:<34} {:>7} {:>5} {:>12} {:>11} {:>12} {:>12} {:>12} {:>12} {:>12}\n", o.name, o.units, t.count,
                     number(t.mean), number(t.std_dev), number(t.min), number(t.p0013), number(t.p50), number(t.p9987),
                     number(t.max));
  }
  for (const auto& f : r.footprints) {
    s += "\n" + f.name + " footprint (3-sigma: 98.89 % of a 2-D normal)\n";
    for (const auto& line : footprint_lines(f)) s += "  " + line + "\n";
  }
  s += "\nlimits\n";
  if (r.limits.empty()) s += "  none given (limits file: montecarlo --limits, or config/wbrv/campaign_limits.json)\n";
  for (const auto& b : r.limits) {
    s += fmt::format("  {} {}: {} of {} runs break it{}{}\n", b.limit.output, limit_text(b.limit), b.runs.size(),
                     b.checked, b.runs.empty() ? "" : ": ", runs_list(b));
  }
  if (!r.failures.empty()) {
    s += fmt::format("\nfailed runs ({})\n", r.failures.size());
    for (std::size_t i = 0; i < r.failures.size() && i < CampaignReport::kListed; ++i) {
      s += fmt::format("  run {}: {}\n", r.failures[i].first, r.failures[i].second);
    }
  }
  if (!r.trajectories.empty()) {
    std::string list;
    for (const auto& t : r.trajectories) list += (list.empty() ? "" : ", ") + t;
    s += "\nkept trajectories: " + list + "\n";
  }
  return s;
}

std::string format_campaign_report_markdown(const CampaignReport& r) {
  std::string s;
  s += "# Campaign report: " + r.file + "\n\n";
  s += fmt::format("Status **{}**: {} runs, {} complete, {} failed, {} not run. Dynamics {}, base seed {}, rlvsim {}, "
                   "{:.1f} s wall in {} session(s), {} rank(s) x {} thread(s).\n\n",
                   r.status, r.runs, r.complete, r.failed, r.not_run, r.dynamics, r.base_seed, r.version, r.wall_time_s,
                   r.sessions, r.ranks, r.threads);
  if (!r.inputs.empty()) {
    s += "## Dispersed inputs\n\n| path | distribution | mode | mean | std |\n|---|---|---|---|---|\n";
    for (const auto& i : r.inputs) {
      s += fmt::format("| `{}` | {} | {} | {} | {} |\n", i.path, i.distribution, i.mode, number(i.stats.mean),
                       number(i.stats.std_dev));
    }
    s += "\n";
  }
  s += "## Outputs (complete runs)\n\nPercentiles: linear interpolation between order statistics (Hyndman and Fan "
       "definition 7, numpy's default); 0.13 % and 99.87 % are mean -+ 3 sigma of a normal.\n\n";
  s += "| output | units | n | mean | std | min | 0.13 % | 50 % | 99.87 % | max |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& o : r.outputs) {
    const auto& t = o.stats;
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", o.name, o.units, t.count, number(t.mean),
                     number(t.std_dev), number(t.min), number(t.p0013), number(t.p50), number(t.p9987), number(t.max));
  }
  for (const auto& f : r.footprints) {
    s += "\n## " + f.name + " footprint\n\n3-sigma covariance ellipse (holds 98.89 % of a 2-D normal).\n\n";
    for (const auto& line : footprint_lines(f)) s += "- " + line + "\n";
  }
  s += "\n## Limits\n\n";
  if (r.limits.empty()) s += "None given.\n";
  if (!r.limits.empty()) s += "| output | limit | runs checked | runs breaking | runs (value) | source |\n|---|---|---|---|---|---|\n";
  for (const auto& b : r.limits) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} |\n", b.limit.output, limit_text(b.limit), b.checked, b.runs.size(),
                     runs_list(b), b.limit.description);
  }
  if (!r.failures.empty()) {
    s += fmt::format("\n## Failed runs ({})\n\n", r.failures.size());
    for (std::size_t i = 0; i < r.failures.size() && i < CampaignReport::kListed; ++i) {
      s += fmt::format("- run {}: {}\n", r.failures[i].first, r.failures[i].second);
    }
  }
  return s;
}

nlohmann::json campaign_report_to_json(const CampaignReport& r) {
  const auto stats = [](const SampleStatistics& t) {
    return nlohmann::json{{"count", t.count}, {"nan_count", t.nan_count}, {"mean", num(t.mean)},
                          {"std", num(t.std_dev)}, {"min", num(t.min)}, {"max", num(t.max)},
                          {"p0.13", num(t.p0013)}, {"p50", num(t.p50)}, {"p99.87", num(t.p9987)}};
  };
  const auto ellipse = [](const CovarianceEllipse& e) {
    return nlohmann::json{{"count", e.count}, {"valid", e.valid}, {"mean", {num(e.mean_x), num(e.mean_y)}},
                          {"covariance", {{num(e.cxx), num(e.cxy)}, {num(e.cxy), num(e.cyy)}}},
                          {"k_sigma", e.k}, {"semi_major", num(e.semi_major)}, {"semi_minor", num(e.semi_minor)},
                          {"angle_rad", num(e.angle_rad)}, {"inside", e.inside}};
  };
  nlohmann::json j;
  j["file"] = r.file;
  j["status"] = r.status;
  j["dynamics"] = r.dynamics;
  j["rlvsim_version"] = r.version;
  j["runs"] = r.runs;
  j["complete"] = r.complete;
  j["failed"] = r.failed;
  j["not_run"] = r.not_run;
  j["base_seed"] = r.base_seed;
  j["percentile_definition"] = "linear interpolation between order statistics, Hyndman & Fan (1996) definition 7";
  j["inputs"] = nlohmann::json::array();
  for (const auto& i : r.inputs) {
    j["inputs"].push_back({{"path", i.path}, {"distribution", i.distribution}, {"mode", i.mode}, {"stats", stats(i.stats)}});
  }
  j["outputs"] = nlohmann::json::object();
  for (const auto& o : r.outputs) {
    nlohmann::json e = stats(o.stats);
    e["units"] = o.units;
    j["outputs"][o.name] = e;
  }
  j["footprints"] = nlohmann::json::array();
  for (const auto& f : r.footprints) {
    j["footprints"].push_back({{"name", f.name},
                               {"downrange_crossrange_m", ellipse(f.range)},
                               {"east_north_m", ellipse(f.east_north)},
                               {"lat0_rad", f.lat0_rad},
                               {"lon0_rad", f.lon0_rad},
                               {"major_axis_azimuth_rad", f.major_azimuth_rad}});
  }
  j["limits"] = nlohmann::json::array();
  for (const auto& b : r.limits) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& [k, v] : b.runs) runs.push_back({{"run", k}, {"value", v}});
    j["limits"].push_back({{"output", b.limit.output},
                           {"min", b.limit.min ? nlohmann::json(*b.limit.min) : nlohmann::json(nullptr)},
                           {"max", b.limit.max ? nlohmann::json(*b.limit.max) : nlohmann::json(nullptr)},
                           {"description", b.limit.description},
                           {"checked", b.checked},
                           {"breaking", runs}});
  }
  j["failures"] = nlohmann::json::array();
  for (const auto& [k, e] : r.failures) j["failures"].push_back({{"run", k}, {"error", e}});
  j["trajectories"] = r.trajectories;
  return j;
}

}  // namespace rlvsim
