#include "core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace icesim::core {

ProgressBar::ProgressBar(double total, std::string label, bool enabled, std::string unit)
    : total_(total),
      label_(std::move(label)),
      unit_(std::move(unit)),
      active_(enabled && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressBar::update(double done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done);
}

void ProgressBar::draw(double done) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = total_ > 0 ? std::min(1.0, done / total_) : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  const int eta_s = static_cast<int>(eta + 0.5);
  if (unit_ == "s") {
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  t = %.1f / %.1f s  %.1fx real time  ETA %02d:%02d ",
                 label_.c_str(), bar, 100 * frac, done, total_, rate, eta_s / 60, eta_s % 60);
  } else {
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.0f / %.0f %s  ETA %02d:%02d ", label_.c_str(), bar,
                 100 * frac, done, total_, unit_.c_str(), eta_s / 60, eta_s % 60);
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!active_) return;
  draw(total_);
  std::fprintf(stderr, "\n");
  active_ = false;
}

}  // namespace icesim::core
