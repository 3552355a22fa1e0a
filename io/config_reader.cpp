#include "io/config_reader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

namespace rlvsim {
namespace {

using nlohmann::json;

std::string display_path(const std::string& path) { return path.empty() ? "/" : path; }

/// Text with control characters escaped as in JSON (\n, \t, \u0001), so
/// that a message stays on one line whatever the keys and values hold.
std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

/// Shortest decimal text that reads back as the same double.
std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

/// A value as the user wrote it, shortened for long arrays and objects.
std::string describe(const json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    return format_number(v.get<double>());  // dump() would print null
  }
  constexpr std::size_t kMaxLength = 60;
  std::string text = v.dump();
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
  return text;
}

/// RFC 6901 escaping of one reference token.
std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i > 0 ? ", " : "") + words[i];
  return out;
}

double read_number(const json& v, const std::string& path) {
  if (!v.is_number()) throw ConfigError(path, "expected a number, got " + describe(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw ConfigError(path, "expected a finite number, got " + describe(v));
  return d;
}

double read_positive(const json& v, const std::string& path) {
  const double d = read_number(v, path);
  if (!(d > 0.0)) throw ConfigError(path, "expected a positive number, got " + describe(v));
  return d;
}

double read_non_negative(const json& v, const std::string& path) {
  const double d = read_number(v, path);
  if (!(d >= 0.0)) {
    throw ConfigError(path, "expected a non-negative number, got " + describe(v));
  }
  return d;
}

double read_in_range(const json& v, const std::string& path, double lo, double hi) {
  const double d = read_number(v, path);
  if (!(d >= lo && d <= hi)) {
    throw ConfigError(path, "expected a number in [" + format_number(lo) + ", " +
                                format_number(hi) + "], got " + describe(v));
  }
  return d;
}

long read_integer(const json& v, const std::string& path) {
  const std::string what = "expected an integer, got " + describe(v);
  if (v.is_number_unsigned()) {
    const auto u = v.get<json::number_unsigned_t>();
    if (u > static_cast<json::number_unsigned_t>(std::numeric_limits<long>::max())) {
      throw ConfigError(path, what + " (too large)");
    }
    return static_cast<long>(u);
  }
  if (v.is_number_integer()) return static_cast<long>(v.get<json::number_integer_t>());
  if (v.is_number_float()) {
    const double d = v.get<double>();
    // 2^63 as a double; every integral double below it in magnitude fits a long.
    constexpr double kLimit = 9223372036854775808.0;
    if (std::isfinite(d) && std::floor(d) == d && d >= -kLimit && d < kLimit) {
      return static_cast<long>(d);
    }
  }
  throw ConfigError(path, what);
}

bool read_boolean(const json& v, const std::string& path) {
  if (!v.is_boolean()) throw ConfigError(path, "expected true or false, got " + describe(v));
  return v.get<bool>();
}

std::string read_string(const json& v, const std::string& path) {
  if (!v.is_string()) throw ConfigError(path, "expected a string, got " + describe(v));
  return v.get<std::string>();
}

std::string read_one_of(const json& v, const std::string& path,
                        std::initializer_list<std::string> allowed) {
  const std::string word = read_string(v, path);
  if (std::find(allowed.begin(), allowed.end(), word) == allowed.end()) {
    throw ConfigError(path, "expected one of " + join(std::vector<std::string>(allowed)) +
                                ", got " + describe(v));
  }
  return word;
}

std::vector<double> read_number_array(const json& v, const std::string& path,
                                      std::size_t expected_size) {
  const std::string expected =
      expected_size == 0 ? "an array of numbers"
                         : "an array of " + std::to_string(expected_size) + " numbers";
  if (!v.is_array()) throw ConfigError(path, "expected " + expected + ", got " + describe(v));
  if (expected_size != 0 && v.size() != expected_size) {
    throw ConfigError(path, "expected " + expected + ", got an array of " +
                                std::to_string(v.size()) + ": " + describe(v));
  }
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(read_number(v[i], path + "/" + std::to_string(i)));
  }
  return out;
}

}  // namespace

// ---- ConfigError --------------------------------------------------------------

ConfigError::ConfigError(std::string path, std::string message)
    : std::runtime_error("config error: " + one_line(display_path(path)) + ": " + one_line(message)),
      path_(std::move(path)),
      message_(std::move(message)) {}

// ---- ConfigNode ---------------------------------------------------------------

ConfigNode::ConfigNode(const nlohmann::json& j, std::string path)
    : json_(&j), path_(std::move(path)) {}

ConfigNode::ConfigNode(const nlohmann::json* j, std::string path)
    : json_(j), path_(std::move(path)) {}

void ConfigNode::require_object() const {
  if (!json_->is_object()) throw ConfigError(path_, "expected an object, got " + describe(*json_));
}

std::string ConfigNode::child_path(const std::string& key) const {
  return path_ + "/" + escape_token(key);
}

const nlohmann::json* ConfigNode::find(const std::string& key) const {
  require_object();
  const auto it = json_->find(key);
  return it == json_->end() ? nullptr : &*it;
}

const nlohmann::json& ConfigNode::get(const std::string& key) const {
  const nlohmann::json* v = find(key);
  if (v == nullptr) throw ConfigError(child_path(key), "missing required key");
  return *v;
}

bool ConfigNode::has(const std::string& key) const { return find(key) != nullptr; }

std::vector<std::string> ConfigNode::keys() const {
  require_object();
  std::vector<std::string> out;
  for (const auto& item : json_->items()) out.push_back(item.key());
  return out;
}

void ConfigNode::expect_only(std::initializer_list<std::string> allowed) const {
  expect_only(std::vector<std::string>(allowed));
}

void ConfigNode::expect_only(const std::vector<std::string>& allowed) const {
  require_object();
  for (const auto& item : json_->items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
      // The path names the offending key itself, so an editor can jump to it.
      throw ConfigError(child_path(item.key()),
                        "unknown key (expected one of " + join(allowed) + ")");
    }
  }
}

ConfigNode ConfigNode::child(const std::string& key) const {
  return ConfigNode(&get(key), child_path(key));
}

ConfigNode ConfigNode::object(const std::string& key) const {
  ConfigNode node = child(key);
  node.require_object();
  return node;
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  const nlohmann::json* v = find(key);
  if (v == nullptr) return std::nullopt;
  return ConfigNode(v, child_path(key));
}

double ConfigNode::number(const std::string& key) const {
  return read_number(get(key), child_path(key));
}

double ConfigNode::number(const std::string& key, double default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_number(*v, child_path(key));
}

double ConfigNode::positive(const std::string& key) const {
  return read_positive(get(key), child_path(key));
}

double ConfigNode::positive(const std::string& key, double default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_positive(*v, child_path(key));
}

double ConfigNode::non_negative(const std::string& key) const {
  return read_non_negative(get(key), child_path(key));
}

double ConfigNode::non_negative(const std::string& key, double default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_non_negative(*v, child_path(key));
}

double ConfigNode::in_range(const std::string& key, double lo, double hi) const {
  return read_in_range(get(key), child_path(key), lo, hi);
}

double ConfigNode::in_range(const std::string& key, double lo, double hi,
                            double default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_in_range(*v, child_path(key), lo, hi);
}

long ConfigNode::integer(const std::string& key) const {
  return read_integer(get(key), child_path(key));
}

long ConfigNode::integer(const std::string& key, long default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_integer(*v, child_path(key));
}

bool ConfigNode::boolean(const std::string& key) const {
  return read_boolean(get(key), child_path(key));
}

bool ConfigNode::boolean(const std::string& key, bool default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_boolean(*v, child_path(key));
}

std::string ConfigNode::string(const std::string& key) const {
  return read_string(get(key), child_path(key));
}

std::string ConfigNode::string(const std::string& key, const std::string& default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_string(*v, child_path(key));
}

std::string ConfigNode::one_of(const std::string& key,
                               std::initializer_list<std::string> allowed) const {
  return read_one_of(get(key), child_path(key), allowed);
}

std::string ConfigNode::one_of(const std::string& key, std::initializer_list<std::string> allowed,
                               const std::string& default_value) const {
  const nlohmann::json* v = find(key);
  return v == nullptr ? default_value : read_one_of(*v, child_path(key), allowed);
}

std::vector<double> ConfigNode::number_array(const std::string& key,
                                             std::size_t expected_size) const {
  return read_number_array(get(key), child_path(key), expected_size);
}

std::vector<std::vector<double>> ConfigNode::number_matrix(const std::string& key,
                                                           std::size_t rows,
                                                           std::size_t columns) const {
  const nlohmann::json& v = get(key);
  const std::string path = child_path(key);
  if (!v.is_array() || v.empty()) {
    throw ConfigError(path, "expected an array of rows (arrays of numbers), got " + describe(v));
  }
  if (rows != 0 && v.size() != rows) {
    throw ConfigError(path, "expected " + std::to_string(rows) + " rows, got " +
                                std::to_string(v.size()));
  }
  std::vector<std::vector<double>> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t width = columns != 0 ? columns : (i == 0 ? 0 : out.front().size());
    out.push_back(read_number_array(v[i], path + "/" + std::to_string(i), width));
    if (i == 0 && out.front().empty()) {
      throw ConfigError(path + "/0", "expected a non-empty array of numbers, got []");
    }
  }
  return out;
}

std::vector<std::string> ConfigNode::string_array(const std::string& key) const {
  const nlohmann::json& v = get(key);
  const std::string path = child_path(key);
  if (!v.is_array()) throw ConfigError(path, "expected an array of strings, got " + describe(v));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(read_string(v[i], path + "/" + std::to_string(i)));
  }
  return out;
}

Eigen::Vector3d ConfigNode::vector3(const std::string& key) const {
  const std::vector<double> v = number_array(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d ConfigNode::vector3(const std::string& key,
                                    const Eigen::Vector3d& default_value) const {
  return has(key) ? vector3(key) : default_value;
}

std::vector<ConfigNode> ConfigNode::array_of_objects(const std::string& key) const {
  const nlohmann::json& v = get(key);
  const std::string path = child_path(key);
  if (!v.is_array()) throw ConfigError(path, "expected an array of objects, got " + describe(v));
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    ConfigNode element(&v[i], path + "/" + std::to_string(i));
    element.require_object();
    out.push_back(element);
  }
  return out;
}

// ---- Reading files ------------------------------------------------------------

namespace {

/// 1-based line and column of byte offset `offset` (0-based) in text.
std::string line_and_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}

/// nlohmann's message without its "[json.exception.xxx.nnn] " prefix.
std::string strip_exception_id(const std::string& what) {
  const auto end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

/// Tracks the JSON pointer of the container being parsed, to name duplicate
/// keys (nlohmann keeps the last silently, which would hide a mistake).
struct ContainerFrame {
  bool is_array = false;
  std::size_t index = 0;       ///< next element index (arrays)
  std::string key;             ///< current member key (objects)
  std::set<std::string> keys;  ///< keys seen so far (objects)
  std::string path;            ///< JSON pointer of this container
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source_name) {
  std::vector<ContainerFrame> stack;
  auto member_path = [&stack]() -> std::string {
    if (stack.empty()) return "";
    const ContainerFrame& parent = stack.back();
    return parent.path + "/" +
           (parent.is_array ? std::to_string(parent.index) : escape_token(parent.key));
  };
  auto element_done = [&stack]() {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  };
  const json::parser_callback_t callback = [&](int /*depth*/, json::parse_event_t event,
                                               json& parsed) -> bool {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        ContainerFrame frame;
        frame.is_array = event == json::parse_event_t::array_start;
        frame.path = member_path();
        stack.push_back(std::move(frame));
        break;
      }
      case json::parse_event_t::key: {
        ContainerFrame& frame = stack.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) {
          throw ConfigError(member_path(), "duplicate key \"" + frame.key + "\" in " +
                                               source_name + " (each key may appear once)");
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        element_done();
        break;
      case json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  };

  try {
    return json::parse(text, callback);
  } catch (const json::parse_error& e) {
    throw ConfigError(source_name, strip_exception_id(e.what()));
  } catch (const json::out_of_range& e) {
    // Number overflow (id 406): "number overflow parsing '1e999'". The
    // exception has no position; locate the literal in the text.
    std::string message = strip_exception_id(e.what());
    const auto open = message.find('\'');
    const auto close = message.rfind('\'');
    if (open != std::string::npos && close > open) {
      const std::string literal = message.substr(open + 1, close - open - 1);
      const auto at = text.find(literal);
      message = "number " + literal + " does not fit a double (finite numbers only)";
      if (at != std::string::npos) message = line_and_column(text, at) + ": " + message;
    }
    throw ConfigError(source_name, message);
  } catch (const json::exception& e) {
    throw ConfigError(source_name, strip_exception_id(e.what()));
  }
}

nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ConfigError(path, "cannot open file: no such file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path, "cannot open file: it is a directory");
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path, "cannot open file: not a regular file (a device, pipe or socket)");
  }
  constexpr std::uintmax_t kMaxBytes = 64u << 20;
  if (std::filesystem::file_size(path, ec) > kMaxBytes) {
    throw ConfigError(path, "cannot open file: larger than 64 MiB, which is no config");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "error while reading the file");
  return parse_json_text(buffer.str(), path);
}

}  // namespace rlvsim
