#pragma once
// Progress of a run on the terminal: a bar with simulated time, real-time factor and ETA.
// Drawn only when stderr is a terminal and not silenced, so redirected output never receives
// control characters.
#include <chrono>
#include <string>

namespace icesim::core {

class ProgressBar {
 public:
  // `enabled` false (e.g. --quiet) or a non-terminal stderr draws nothing.
  ProgressBar(double total, std::string label, bool enabled, std::string unit = "s");
  void update(double done);
  void finish();
  bool active() const { return active_; }

 private:
  void draw(double done);
  double total_;
  std::string label_;
  std::string unit_;
  bool active_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace icesim::core
