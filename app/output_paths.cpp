#include "app/output_paths.h"

#include <filesystem>
#include <iostream>
#include <set>

#include "io/config_reader.h"

namespace rlvsim::app {

namespace fs = std::filesystem;

namespace {

fs::path canonical_or_empty(const std::string& p) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  if (ec) return {};
  const fs::path canonical = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : canonical;
}

/// Adds the existing files named by the strings of j (relative to base); reads the JSON ones for theirs.
void collect_named_files(const nlohmann::json& j, const fs::path& base, std::set<fs::path>& seen,
                         std::vector<CommandInput>& out, int depth) {
  if (j.is_object() || j.is_array()) {
    for (const auto& item : j) collect_named_files(item, base, seen, out, depth);
    return;
  }
  if (!j.is_string()) return;
  const std::string& s = j.get_ref<const std::string&>();
  if (s.empty() || s.size() > 4096 || s.find('\n') != std::string::npos) return;
  std::error_code ec;
  const fs::path file = fs::path(s).is_absolute() ? fs::path(s) : base / s;
  if (!fs::is_regular_file(file, ec)) return;
  const fs::path key = canonical_or_empty(file.string());
  if (!seen.insert(key).second) return;
  out.push_back({file.string(), "a file the config names"});
  if (file.extension() != ".json" || depth >= 4) return;
  try {
    collect_named_files(read_json_file(file.string()), file.parent_path(), seen, out, depth + 1);
  } catch (const std::exception&) {
    // Not a readable JSON file: the command's own reading reports it.
  }
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool equivalent = fs::equivalent(a, b, ec);
    if (!ec) return equivalent;
  }
  const fs::path ca = canonical_or_empty(a);
  return !ca.empty() && ca == canonical_or_empty(b);
}

std::vector<CommandInput> config_json_inputs(const nlohmann::json& config, const std::string& base_directory) {
  std::vector<CommandInput> out;
  std::set<fs::path> seen;
  collect_named_files(config, base_directory, seen, out, 0);
  return out;
}

std::vector<CommandInput> config_inputs(const std::string& config_path) {
  std::vector<CommandInput> out{{config_path, "the config file"}};
  try {
    const auto named = config_json_inputs(read_json_file(config_path), canonical_or_empty(config_path).parent_path());
    out.insert(out.end(), named.begin(), named.end());
  } catch (const std::exception&) {
    // An unreadable config: the command's own reading reports it.
  }
  return out;
}

bool refuse_output_over_input(const std::string& command, const std::string& output,
                              const std::vector<CommandInput>& inputs) {
  for (const CommandInput& input : inputs) {
    if (same_file(output, input.path)) {
      std::cerr << command << " error: output " << output << " is also an input (" << input.role
                << "); nothing was written\n";
      return true;
    }
  }
  return false;
}

bool refuse_empty_output(const std::string& command, const std::string& option, const std::string& value) {
  if (!value.empty()) return false;
  std::cerr << command << " error: " << option << " is empty; give a file name\n";
  return true;
}

bool refuse_missing_input(const std::string& command, const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return false;
  std::cerr << command << " error: input file '" << path << "' does not exist\n";
  return true;
}

}  // namespace rlvsim::app
