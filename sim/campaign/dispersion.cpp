#include "sim/campaign/dispersion.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include <Eigen/Cholesky>
#include <fmt/format.h>

namespace rlvsim {

namespace {

std::string parameter_path(std::size_t i) { return fmt::format("/dispersion/parameters/{}", i); }

/// Every string of j that names an existing file relative to folder becomes that file's absolute path.
void absolutize_file_strings(nlohmann::json& j, const std::filesystem::path& folder) {
  if (j.is_object() || j.is_array()) {
    for (auto& v : j) absolutize_file_strings(v, folder);
    return;
  }
  if (!j.is_string()) return;
  const std::filesystem::path p(j.get<std::string>());
  if (p.empty() || p.is_absolute()) return;
  std::error_code error;
  const std::filesystem::path candidate = (folder / p).lexically_normal();
  if (std::filesystem::is_regular_file(candidate, error)) j = std::filesystem::absolute(candidate).string();
}

/// The tokens of a JSON pointer (RFC 6901: "~1" is "/", "~0" is "~").
std::vector<std::string> pointer_tokens(const std::string& pointer, const std::string& error_path) {
  if (pointer.empty() || pointer[0] != '/') {
    throw ConfigError(error_path, "expected a JSON pointer starting with '/', got \"" + pointer + "\"");
  }
  std::vector<std::string> tokens;
  std::size_t start = 1;
  while (true) {
    const std::size_t slash = pointer.find('/', start);
    std::string t = pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    std::string u;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '~' && k + 1 < t.size() && (t[k + 1] == '0' || t[k + 1] == '1')) {
        u += t[k + 1] == '0' ? '~' : '/';
        ++k;
      } else {
        u += t[k];
      }
    }
    tokens.push_back(u);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return tokens;
}

/// The number at `pointer` in config, inlining sub-section files on the way (file comment).
nlohmann::json& resolve_number(nlohmann::json& config, const std::string& base_directory, const std::string& pointer,
                               const std::string& error_path) {
  nlohmann::json* node = &config;
  std::filesystem::path base(base_directory);
  std::string walked;
  for (const std::string& token : pointer_tokens(pointer, error_path)) {
    if (node->is_string()) {
      // A sub-section named as a file: inline it.
      std::filesystem::path file(node->get<std::string>());
      if (file.is_relative()) file = base / file;
      file = file.lexically_normal();
      nlohmann::json loaded;
      try {
        loaded = read_json_file(file.string());
      } catch (const ConfigError& e) {
        throw ConfigError(error_path, fmt::format("{} names the file \"{}\", which cannot be read as JSON: {}",
                                                  walked.empty() ? "/" : walked, file.string(), e.message()));
      }
      base = file.parent_path();
      absolutize_file_strings(loaded, base);
      *node = std::move(loaded);
    }
    if (node->is_object()) {
      const auto it = node->find(token);
      if (it == node->end()) {
        throw ConfigError(error_path, fmt::format("\"{}\": no key \"{}\" at {}", pointer, token,
                                                  walked.empty() ? "/" : walked));
      }
      node = &*it;
    } else if (node->is_array()) {
      std::size_t index = 0;
      const bool digits = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos &&
                          (token.size() == 1 || token[0] != '0');
      if (digits) index = std::stoul(token);
      if (!digits || index >= node->size()) {
        throw ConfigError(error_path, fmt::format("\"{}\": no element {} in the array at {} (size {})", pointer,
                                                  token, walked.empty() ? "/" : walked, node->size()));
      }
      node = &(*node)[index];
    } else {
      throw ConfigError(error_path, fmt::format("\"{}\": {} is a {}, not an object or array", pointer,
                                                walked.empty() ? "/" : walked, node->type_name()));
    }
    walked += "/" + token;
  }
  if (!node->is_number()) {
    throw ConfigError(error_path, fmt::format("\"{}\" is a {}, not a number", pointer, node->type_name()));
  }
  return *node;
}

}  // namespace

std::string to_string(DispersionDistribution d) {
  switch (d) {
    case DispersionDistribution::kNormal: return "normal";
    case DispersionDistribution::kTruncatedNormal: return "truncated_normal";
    case DispersionDistribution::kUniform: return "uniform";
  }
  return "unknown";
}

std::string to_string(DispersionMode m) {
  switch (m) {
    case DispersionMode::kSet: return "set";
    case DispersionMode::kScale: return "scale";
    case DispersionMode::kOffset: return "offset";
  }
  return "unknown";
}

DispersionSpec parse_dispersion(const ConfigNode& node) {
  node.expect_only({"runs", "base_seed", "parameters", "correlations", "solver", "description", "provenance"});
  DispersionSpec spec;
  spec.source = node.json();
  spec.runs = node.integer("runs", 100);
  if (node.has("solver")) {
    spec.solver = node.object("solver").json();
    spec.solver.erase("description");  // the reason for the settings, not a setting
  }
  if (spec.runs <= 0) throw ConfigError(node.path() + "/runs", "expected a positive number of runs");
  if (node.has("base_seed")) {
    const nlohmann::json& s = node.json().at("base_seed");
    if (s.is_number_unsigned()) {
      spec.base_seed = s.get<std::uint64_t>();
    } else if (s.is_number_integer() && s.get<long long>() >= 0) {
      spec.base_seed = static_cast<std::uint64_t>(s.get<long long>());
    } else {
      throw ConfigError(node.path() + "/base_seed", "expected a non-negative integer, got " + s.dump());
    }
  }
  for (const ConfigNode& p : node.array_of_objects("parameters")) {
    p.expect_only({"path", "distribution", "mean", "sigma", "min", "max", "mode", "description"});
    DispersionParameter d;
    d.path = p.string("path");
    const std::string dist = p.one_of("distribution", {"normal", "truncated_normal", "uniform"});
    const std::string mode = p.one_of("mode", {"set", "scale", "offset"}, "set");
    d.mode = mode == "scale" ? DispersionMode::kScale : mode == "offset" ? DispersionMode::kOffset : DispersionMode::kSet;
    if (dist == "normal") {
      d.distribution = DispersionDistribution::kNormal;
      d.mean = p.number("mean");
      d.sigma = p.non_negative("sigma");
      if (p.has("min") || p.has("max")) throw ConfigError(p.path(), "min and max belong to truncated_normal or uniform");
    } else if (dist == "truncated_normal") {
      d.distribution = DispersionDistribution::kTruncatedNormal;
      d.mean = p.number("mean");
      d.sigma = p.positive("sigma");
      d.min = p.number("min");
      d.max = p.number("max");
    } else {
      d.distribution = DispersionDistribution::kUniform;
      d.min = p.number("min");
      d.max = p.number("max");
      if (p.has("mean") || p.has("sigma")) throw ConfigError(p.path(), "mean and sigma belong to normal distributions");
    }
    if (d.distribution != DispersionDistribution::kNormal && !(d.min < d.max)) {
      throw ConfigError(p.path() + "/max", fmt::format("expected max > min ({}), got {}", d.min, d.max));
    }
    spec.parameters.push_back(d);
  }
  if (spec.parameters.empty()) throw ConfigError(node.path() + "/parameters", "expected at least one parameter");

  const std::size_t n = spec.parameters.size();
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  if (node.has("correlations")) {
    for (const ConfigNode& c : node.array_of_objects("correlations")) {
      c.expect_only({"a", "b", "rho"});
      const long a = c.integer("a"), b = c.integer("b");
      for (const auto& [key, v] : {std::pair{"a", a}, std::pair{"b", b}}) {
        if (v < 0 || static_cast<std::size_t>(v) >= n) {
          throw ConfigError(c.path() + "/" + key, fmt::format("expected a parameter index 0..{}, got {}", n - 1, v));
        }
      }
      if (a == b) throw ConfigError(c.path() + "/b", "a parameter is not correlated with itself");
      const double rho = c.in_range("rho", -1.0, 1.0);
      if (R(a, b) != 0.0) throw ConfigError(c.path(), fmt::format("pair ({}, {}) given twice", a, b));
      R(a, b) = R(b, a) = rho;
      spec.correlations.push_back({static_cast<std::size_t>(a), static_cast<std::size_t>(b), rho});
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) {
    throw ConfigError(node.path() + "/correlations",
                      "the correlation matrix is not positive definite (e.g. rho = +-1, or inconsistent pairs)");
  }
  spec.cholesky = llt.matrixL();
  return spec;
}

std::uint64_t splitmix64_combine(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a ^ (b * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL);
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t run_seed(std::uint64_t base_seed, std::uint64_t run_index) {
  return splitmix64_combine(base_seed, run_index);
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normal_quantile(double p) {
  // Wichura, M. J. (1988), Algorithm AS 241, Applied Statistics 37(3), 477-484: PPND16.
  const double q = p - 0.5;
  if (std::abs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q *
           (((((((r * 2509.0809287301226727 + 33430.575583588128105) * r + 67265.770927008700853) * r +
                45921.953931549871457) * r + 13731.693765509461125) * r + 1971.5909503065514427) * r +
             133.14166789178437745) * r + 3.387132872796366608) /
           (((((((r * 5226.495278852545925 + 28729.085735721942674) * r + 39307.89580009271061) * r +
                21213.794301586595867) * r + 5394.1960214247511077) * r + 687.1870074920579083) * r +
             42.313330701600911252) * r + 1.0);
  }
  double r = std::sqrt(-std::log(q < 0.0 ? p : 1.0 - p));
  double value;
  if (r <= 5.0) {
    r -= 1.6;
    value = (((((((r * 7.7454501427834140764e-4 + 0.0227238449892691845833) * r + 0.24178072517745061177) * r +
                 1.27045825245236838258) * r + 3.64784832476320460504) * r + 5.7694972214606914055) * r +
              4.6303378461565452959) * r + 1.42343711074968357734) /
            (((((((r * 1.05075007164441684324e-9 + 5.475938084995344946e-4) * r + 0.0151986665636164571966) * r +
                 0.14810397642748007459) * r + 0.68976733498510000455) * r + 1.6763848301838038494) * r +
              2.05319162663775882187) * r + 1.0);
  } else {
    r -= 5.0;
    value = (((((((r * 2.01033439929228813265e-7 + 2.71155556874348757815e-5) * r + 0.0012426609473880784386) * r +
                 0.026532189526576123093) * r + 0.29656057182850489123) * r + 1.7848265399172913358) * r +
              5.4637849111641143699) * r + 6.6579046435011037772) /
            (((((((r * 2.04426310338993978564e-15 + 1.4215117583164458887e-7) * r + 1.8463183175100546818e-5) * r +
                 7.868691311456132591e-4) * r + 0.0148753612908506148525) * r + 0.13692988092273580531) * r +
              0.59983220655588793769) * r + 1.0);
  }
  return q < 0.0 ? -value : value;
}

std::vector<double> sample_run(const DispersionSpec& spec, std::uint64_t run_index) {
  const std::uint64_t seed = run_seed(spec.base_seed, run_index);
  const std::size_t n = spec.parameters.size();
  Eigen::VectorXd z(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    std::mt19937_64 stream(splitmix64_combine(seed, i));
    const double u = (static_cast<double>(stream() >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
    z(static_cast<Eigen::Index>(i)) = normal_quantile(u);
  }
  const Eigen::VectorXd w = spec.cholesky.rows() == static_cast<Eigen::Index>(n) ? Eigen::VectorXd(spec.cholesky * z) : z;
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DispersionParameter& p = spec.parameters[i];
    const double wi = w(static_cast<Eigen::Index>(i));
    switch (p.distribution) {
      case DispersionDistribution::kNormal: out[i] = p.mean + p.sigma * wi; break;
      case DispersionDistribution::kUniform: out[i] = p.min + (p.max - p.min) * normal_cdf(wi); break;
      case DispersionDistribution::kTruncatedNormal: {
        const double lo = normal_cdf((p.min - p.mean) / p.sigma), hi = normal_cdf((p.max - p.mean) / p.sigma);
        double pt = lo + (hi - lo) * normal_cdf(wi);
        pt = std::clamp(pt, 1e-300, 1.0 - 0x1.0p-53);
        out[i] = std::clamp(p.mean + p.sigma * normal_quantile(pt), p.min, p.max);
        break;
      }
    }
  }
  return out;
}

nlohmann::json apply_dispersion(nlohmann::json config, const std::string& base_directory, const DispersionSpec& spec,
                                const std::vector<double>& samples) {
  if (samples.size() != spec.parameters.size()) {
    throw std::invalid_argument(fmt::format("apply_dispersion: {} samples for {} parameters", samples.size(),
                                            spec.parameters.size()));
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const DispersionParameter& p = spec.parameters[i];
    nlohmann::json& v = resolve_number(config, base_directory, p.path, parameter_path(i) + "/path");
    const double nominal = v.get<double>();
    switch (p.mode) {
      case DispersionMode::kSet: v = samples[i]; break;
      case DispersionMode::kScale: v = nominal * samples[i]; break;
      case DispersionMode::kOffset: v = nominal + samples[i]; break;
    }
  }
  return config;
}

void check_dispersion_paths(const nlohmann::json& config, const std::string& base_directory,
                            const DispersionSpec& spec) {
  static_cast<void>(apply_dispersion(config, base_directory, spec, std::vector<double>(spec.parameters.size(), 0.0)));
}

}  // namespace rlvsim
