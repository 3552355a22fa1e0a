#pragma once
// Running a shell command from a CLI test: its exit code and its stdout and
// stderr together. Shared by the tests of the rlvsim command line.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <doctest/doctest.h>

namespace rlvsim::test {

struct ShellResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

inline ShellResult shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace rlvsim::test
