#pragma once
// Which campaign `rlvsim montecarlo` asks for, resolved into a Campaign: the
// mission config, the dispersion spec and the limits, each from the file the
// user named, else from the file that holds the others, else, for the
// embedded default mission, from its data folder.
//
//   config:     CONFIG, else the embedded default mission (sim/run/job.h,
//               default_job_config; its data folder default_job_data_directory)
//   dispersion: the "dispersion" section of --dispersion FILE, else of
//               CONFIG, else (default mission) <data folder>/dispersion.json;
//               a CONFIG without one is a ConfigError at /dispersion
//   limits:     the "limits" section of --limits FILE, else of the spec's
//               file, else (default mission) <data folder>/campaign_limits.json
//               if it exists, else none; checked against the campaign's
//               outputs (io/campaign_report.h, parse_campaign_limits)
//   --dynamics replaces /dynamics; a "limits" section of CONFIG is dropped
//   from the config as run.
//
// Errors: ConfigError naming the JSON path and, in brackets, the file it is
// in; a file that cannot be read throws as io/config_reader.h says.

#include <string>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign.h"

namespace rlvsim {

/// The files named on the command line ("" where not given).
struct CampaignRequest {
  std::string config;      ///< mission config; "": the embedded default mission
  std::string dispersion;  ///< file with a "dispersion" section
  std::string limits;      ///< file with a "limits" section
  std::string dynamics;    ///< override /dynamics: "six_dof", "point_mass" or ""
};

struct ResolvedCampaign {
  Campaign campaign;
  nlohmann::json limits = nullptr;  ///< the "limits" section checked, null if none
  std::string spec_source;          ///< the file the dispersion spec came from
  std::string limits_source;        ///< the file the limits came from, "" if none
};

/// Reads and checks the files of a request (see the file comment).
ResolvedCampaign resolve_campaign(const CampaignRequest& request);

}  // namespace rlvsim
