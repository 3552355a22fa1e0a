#pragma once
// The checks every command makes on its file arguments before it writes
// anything: an input that does not exist, an output option given empty, and
// an output path that names one of the command's inputs (the config, the run
// or campaign file read), which writing would destroy. Each failed check is
// one line on stderr, "<command> error: ...", and the command exits 2.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rlvsim::app {

/// A file a command reads, and how the refusal names it ("the run file").
struct CommandInput {
  std::string path;
  std::string role;
};

/// True if a and b name the same file: std::filesystem::equivalent when both
/// exist (hard and symbolic links), else their weakly canonical absolute paths.
bool same_file(const std::string& a, const std::string& b);

/// The config file and the files its JSON names that exist (section files,
/// read in turn for theirs, and data files), resolved as the config reader
/// does: relative to the folder of the file naming them.
std::vector<CommandInput> config_inputs(const std::string& config_path);
/// The same for a config already read (the embedded default job), its files under base_directory.
std::vector<CommandInput> config_json_inputs(const nlohmann::json& config, const std::string& base_directory);

/// If output is one of inputs: prints "<command> error: output FILE is also an
/// input (ROLE); nothing was written" and returns true.
bool refuse_output_over_input(const std::string& command, const std::string& output,
                              const std::vector<CommandInput>& inputs);
/// If value is empty: prints "<command> error: OPTION is empty; give a file name" and returns true.
bool refuse_empty_output(const std::string& command, const std::string& option, const std::string& value);
/// If path is not an existing file: prints "<command> error: input file 'PATH' does not exist" and returns true.
bool refuse_missing_input(const std::string& command, const std::string& path);

}  // namespace rlvsim::app
