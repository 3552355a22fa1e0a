#pragma once
// The report of a Monte Carlo campaign file (`rlvsim report CAMPAIGN.h5`;
// layout in sim/campaign/campaign_file.h), computed from the file alone:
//   - the campaign: status, runs complete / failed / not run, seed, version;
//   - each dispersed input: sample mean and standard deviation;
//   - each output (/runs/<output>, complete runs only): count, mean, standard
//     deviation, min, max and the 0.13 / 50 / 99.87 % percentiles
//     (io/campaign_statistics.h gives the definitions);
//   - the landing footprint: the 3-sigma covariance ellipse of the touch-down
//     (downrange, crossrange) [m], and of the touch-down point in local
//     east/north metres about the mean latitude/longitude (plane tangent to
//     the WGS-84 ellipsoid: east = (lon - lon0) N cos(lat0), north =
//     (lat - lat0) M, with N, M the prime-vertical and meridian radii of
//     curvature at lat0; the error of this plane is of order (d / R)^2, below
//     1e-4 relative for a footprint of tens of km); the ellipse's orientation
//     is the azimuth of its major axis (from north, towards east);
//     the same for the booster impact point;
//   - the runs that broke a limit: the limits come from the campaign file's
//     "limits" attribute, written by `rlvsim montecarlo` from its limits file
//     (config/wbrv/campaign_limits.json for the default mission):
//       limits [ {output: a /runs output name, max and/or min: the bound in the
//                 output's units, description: where the limit comes from} ]
//     A run breaks a limit when its value is above max or below min (a NaN
//     value breaks nothing: it is not reached). Failed runs are listed too.
// Texts: screen, Markdown, JSON (the JSON lists every breaking run; the
// texts the first kListed of each limit).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/campaign_statistics.h"

namespace rlvsim {

struct CampaignLimit {
  std::string output;
  std::optional<double> min, max;
  std::string description;
};

/// Parses a limits list (node path e.g. "/limits"); ConfigError naming
/// /limits/<i>/<key> for a bad entry, and for an output not in output_names
/// (when output_names is not empty).
std::vector<CampaignLimit> parse_campaign_limits(const nlohmann::json& limits, const std::string& json_path,
                                                 const std::vector<std::string>& output_names = {});

struct CampaignOutputStatistics {
  std::string name, units, description;
  SampleStatistics stats;
};

struct CampaignInputStatistics {
  std::string path, distribution, mode;
  SampleStatistics stats;
};

struct FootprintEllipse {
  std::string name;  ///< "touch-down", "booster impact"
  CovarianceEllipse range;  ///< x downrange, y crossrange [m] (touch-down only; count 0 otherwise)
  CovarianceEllipse east_north;  ///< x east, y north [m] about (lat0, lon0)
  double lat0_rad = 0.0, lon0_rad = 0.0;  ///< mean latitude and longitude of the points
  double major_azimuth_rad = 0.0;  ///< [rad] azimuth of the east/north major axis, from north towards east, in [0, pi)
};

struct LimitBreach {
  CampaignLimit limit;
  std::vector<std::pair<std::size_t, double>> runs;  ///< run index, value
  std::size_t checked = 0;  ///< complete runs with a finite value
};

struct CampaignReport {
  static constexpr std::size_t kListed = 20;
  std::string file, status, dynamics, version;
  std::size_t runs = 0, complete = 0, failed = 0, not_run = 0;
  unsigned long long base_seed = 0;
  double wall_time_s = 0.0;
  long sessions = 0, ranks = 0, threads = 0;
  std::vector<CampaignInputStatistics> inputs;
  std::vector<CampaignOutputStatistics> outputs;
  std::vector<FootprintEllipse> footprints;
  std::vector<LimitBreach> limits;
  std::vector<std::pair<std::size_t, std::string>> failures;  ///< index, error
  std::vector<std::string> trajectories;  ///< kept runs
};

/// Builds the report (throws std::runtime_error naming the file on a file that is not a campaign).
CampaignReport build_campaign_report(const std::string& h5_path);

std::string format_campaign_report_text(const CampaignReport& report);
std::string format_campaign_report_markdown(const CampaignReport& report);
nlohmann::json campaign_report_to_json(const CampaignReport& report);

/// Local east/north [m] of (lat, lon) about (lat0, lon0) on the WGS-84 tangent plane (file comment).
void wgs84_east_north(double lat0_rad, double lon0_rad, double lat_rad, double lon_rad, double& east_m,
                      double& north_m);

}  // namespace rlvsim
