#include "sim/campaign/campaign_request.h"

#include <filesystem>

#include "io/campaign_report.h"
#include "io/config_reader.h"
#include "sim/run/job.h"

namespace rlvsim {

namespace {

std::string folder_of(const std::string& file) {
  return std::filesystem::absolute(std::filesystem::path(file)).parent_path().string();
}

/// The file holding the "dispersion" section, and its name.
nlohmann::json spec_file_of(const CampaignRequest& q, const nlohmann::json& config, const std::string& base,
                            std::string& source) {
  nlohmann::json spec_file;
  if (!q.dispersion.empty()) {
    spec_file = read_json_file(q.dispersion);
    source = q.dispersion;
  } else if (config.is_object() && config.contains("dispersion")) {
    spec_file = config;
    source = q.config;
  } else if (q.config.empty()) {
    source = base + "/dispersion.json";
    spec_file = read_json_file(source);
  } else {
    throw ConfigError("/dispersion", "no dispersion spec: give --dispersion FILE or a \"dispersion\" section in " +
                                         q.config);
  }
  if (!spec_file.is_object() || !spec_file.contains("dispersion")) {
    throw ConfigError("/dispersion", "missing required key in " + source);
  }
  return spec_file;
}

/// The file holding the "limits" section (null if none), and its name.
nlohmann::json limits_file_of(const CampaignRequest& q, const nlohmann::json& spec_file,
                              const std::string& spec_source, const std::string& base, std::string& source) {
  nlohmann::json limits_file;
  if (!q.limits.empty()) {
    limits_file = read_json_file(q.limits);
    source = q.limits;
    if (!limits_file.is_object() || !limits_file.contains("limits")) {
      throw ConfigError("/limits", "missing required key in " + q.limits);
    }
  } else if (spec_file.contains("limits")) {
    limits_file = spec_file;
    source = spec_source;
  } else if (q.config.empty() && std::filesystem::exists(base + "/campaign_limits.json")) {
    source = base + "/campaign_limits.json";
    limits_file = read_json_file(source);
  }
  return limits_file;
}

}  // namespace

ResolvedCampaign resolve_campaign(const CampaignRequest& q) {
  ResolvedCampaign r;
  nlohmann::json config;
  std::string base;
  if (q.config.empty()) {
    config = default_job_config();
    base = default_job_data_directory();
  } else {
    config = read_json_file(q.config);
    base = folder_of(q.config);
  }
  const nlohmann::json spec_file = spec_file_of(q, config, base, r.spec_source);
  DispersionSpec spec;
  try {
    spec = parse_dispersion(ConfigNode(spec_file.at("dispersion"), "/dispersion"));
  } catch (const ConfigError& e) {
    throw ConfigError(e.path() + " (" + r.spec_source + ")", e.message());
  }
  const nlohmann::json limits_file = limits_file_of(q, spec_file, r.spec_source, base, r.limits_source);
  if (config.is_object()) config.erase("limits");
  JobOverrides overrides;
  if (!q.dynamics.empty()) overrides.dynamics = q.dynamics;
  config = apply_overrides(std::move(config), overrides);
  r.campaign = make_campaign(std::move(config), base, std::move(spec));
  if (limits_file.is_object() && limits_file.contains("limits")) {
    std::vector<std::string> names;
    for (const auto& out : r.campaign.outputs) names.push_back(out.name);
    try {
      parse_campaign_limits(limits_file.at("limits"), "/limits", names);
    } catch (const ConfigError& e) {
      throw ConfigError(e.path() + " (" + r.limits_source + ")", e.message());
    }
    r.limits = limits_file.at("limits");
  }
  return r;
}

}  // namespace rlvsim
