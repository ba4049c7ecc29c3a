// Running the built vppsim binary from a test, and reading what it wrote:
// the helpers the command-line tests share.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace vppsim::test_support {

struct CommandResult {
  int status;          // exit status
  std::string output;  // stdout and stderr, interleaved
};

// Runs `ENVIRONMENT vppsim ARGS` through the shell (VPPSIM_BINARY is set by
// tests/CMakeLists.txt); environment is e.g. "PATH=/nonexistent".
inline CommandResult runVppsim(const std::string& args, const std::string& environment = "") {
  const std::string cmd = environment + " " + std::string(VPPSIM_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int raw = pclose(pipe);
  return {WEXITSTATUS(raw), out};
}

// A fresh, empty folder $TMPDIR/vppsim-NAME; names are unique per test so
// that tests running in parallel never share one.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vppsim-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The whole file, byte for byte ("" if it cannot be read).
inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace vppsim::test_support
