#pragma once
// Test-only sea state: still water (no waves) with a uniform current, finite or infinite depth.
#include <limits>

#include "core/water_kinematics.hpp"

namespace icesim::gear::testing {

class UniformCurrentWater final : public core::WaterKinematics {
 public:
  explicit UniformCurrentWater(core::Vec3 current = core::Vec3::Zero(),
                               double depth_m = std::numeric_limits<double>::infinity(),
                               double density_kg_m3 = 1025.0)
      : current_(current), depth_(depth_m), rho_(density_kg_m3) {}
  void elevation(double, std::span<const double> x, std::span<const double>,
                 std::span<double> eta) const override {
    for (std::size_t i = 0; i < x.size(); ++i) eta[i] = 0.0;
  }
  void kinematics(double, std::span<const double> x, std::span<const double>,
                  std::span<const double>, std::span<double> u, std::span<double> v,
                  std::span<double> w, std::span<double> ax, std::span<double> ay,
                  std::span<double> az, std::span<double> p) const override {
    for (std::size_t i = 0; i < x.size(); ++i) {
      u[i] = current_.x();
      v[i] = current_.y();
      w[i] = current_.z();
      ax[i] = ay[i] = az[i] = p[i] = 0.0;
    }
  }
  double water_density() const override { return rho_; }
  double gravity() const override { return 9.80665; }
  double water_depth() const override { return depth_; }
  core::Vec3 current() const override { return current_; }

 private:
  core::Vec3 current_;
  double depth_, rho_;
};

}  // namespace icesim::gear::testing
