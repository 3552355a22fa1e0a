#include "app/report_files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace rlvsim::app {

namespace {

std::string reason(const char* otherwise) { return errno != 0 ? std::strerror(errno) : otherwise; }

void write_text_file(const std::string& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out.is_open()) throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason("cannot open it")));
  errno = 0;
  out << text;
  out.close();
  if (out.fail()) throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason("the write failed")));
}

}  // namespace

void write_report_files(const std::string& markdown_path, const std::string& markdown, const std::string& json_path,
                        const nlohmann::json& json) {
  write_text_file(markdown_path, markdown);
  write_text_file(json_path, json.dump(2) + '\n');
}

std::string report_path_beside(const std::string& input, const std::string& suffix) {
  const std::string stem = input.size() > 3 && input.ends_with(".h5") ? input.substr(0, input.size() - 3) : input;
  return stem + suffix;
}

}  // namespace rlvsim::app
