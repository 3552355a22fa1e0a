#pragma once
// Runs a shell command for the benchmarks: its output (stdout and stderr),
// exit code and wall time, the process's start-up and exit included.
// Benchmark support only, not part of the libraries.

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <string>

namespace rlvsim::bench {

struct Shell {
  int exit_code = -1;
  std::string output;
  double wall_s = 0.0;  ///< [s] from popen to pclose
};

inline Shell shell(const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  Shell r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace rlvsim::bench
