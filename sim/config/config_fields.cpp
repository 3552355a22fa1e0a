#include "sim/config/config_fields.h"

namespace rlvsim {

namespace {
// Constructed on first use: the tables register during static initialisation,
// in whatever order the linker places their files.
std::vector<ConfigKeyTable>& registry() {
  static std::vector<ConfigKeyTable> tables;
  return tables;
}
}  // namespace

const std::vector<ConfigKeyTable>& config_key_tables() { return registry(); }

void detail::register_config_keys(ConfigKeyTable table) { registry().push_back(std::move(table)); }

std::string resolve_data_file(const std::string& base_directory, const std::string& file) {
  std::filesystem::path p(file);
  if (p.is_relative() && !base_directory.empty()) p = std::filesystem::path(base_directory) / p;
  return p.lexically_normal().string();
}

}  // namespace rlvsim
