#pragma once
// The one path by which the report commands (report of a run or a campaign,
// compare) write their Markdown and JSON files. Every write is checked: a
// file that cannot be opened, written or closed is an error naming it and
// the reason, and the command then claims nothing ("wrote ..." is printed
// only after both files are complete).

#include <string>

#include <nlohmann/json.hpp>

namespace rlvsim::app {

/// Writes `markdown` to markdown_path, then `json` (dump(2) and a newline) to
/// json_path. Throws std::runtime_error "cannot write 'PATH': REASON" at the
/// first that fails (the JSON file is then not touched if the Markdown failed).
void write_report_files(const std::string& markdown_path, const std::string& markdown, const std::string& json_path,
                        const nlohmann::json& json);

/// The default report path of an input file: its name without ".h5", then suffix (".report.md").
std::string report_path_beside(const std::string& input, const std::string& suffix);

}  // namespace rlvsim::app
