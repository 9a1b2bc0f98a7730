#pragma once
// Shared by the vessel response tests: one deep-water regular wave, and the amplitude of one
// frequency in a sampled series.
#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <vector>

#include "hydro/sea_state.hpp"

namespace icesim::vessel_testing {

// Amplitude a (m), frequency w (rad/s), direction dir (rad), deep-water k = w^2 / g.
inline std::shared_ptr<hydro::SeaState> regular_wave(double a, double w, double dir, double g,
                                                     double phase_rad) {
  hydro::WaveComponents c;
  c.amplitude_m = {a};
  c.omega_rad_s = {w};
  c.k_rad_m = {w * w / g};
  c.direction_rad = {dir};
  c.phase_rad = {phase_rad};
  hydro::SeaEnvironment env;
  env.gravity_m_s2 = g;
  return std::make_shared<hydro::SeaState>(c, env);
}

// Amplitude of the w-component of z(t) (least squares on cos, sin, 1 over whole periods).
inline double harmonic_amplitude(const std::vector<double>& t, const std::vector<double>& z,
                                 double w) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = std::cos(w * t[i]);
    a(r, 1) = std::sin(w * t[i]);
    a(r, 2) = 1.0;
    b(r) = z[i];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return std::hypot(c[0], c[1]);
}

}  // namespace icesim::vessel_testing
