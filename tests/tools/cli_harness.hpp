#pragma once
// Runs the real icesim program for end-to-end tests and captures what it prints.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace icesim::testing {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh scratch directory per test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("icesim-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline CliResult run_icesim(const std::string& args, const std::filesystem::path& dir) {
  const std::string out = (dir / "stdout.txt").string();
  const std::string err = (dir / "stderr.txt").string();
  const std::string cmd =
      std::string(ICESIM_BINARY) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// The number after `key` in a command's output (NaN if absent): benchmark reports.
inline double number_after(const std::string& out, const std::string& key) {
  const auto p = out.find(key);
  if (p == std::string::npos) return std::nan("");
  return std::stod(out.substr(p + key.size()));
}

inline std::string example(const std::string& name) {
  return std::string(ICESIM_SOURCE_DIR) + "/scenarios/" + name;
}

}  // namespace icesim::testing
