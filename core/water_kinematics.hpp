#pragma once
// The incident water field as blocks see it: elevation, velocity, acceleration and dynamic pressure
// at points. hydro::SeaState implements it; ice/, vessel/ and gear/ receive it from the builder.
// Points are global (z up, still water at z = 0). Batch methods exist because floes and cable
// nodes ask for hundreds of points per step: implementations vectorise over the batch.
#include <span>

#include "core/types.hpp"

namespace icesim::core {

class WaterKinematics {
 public:
  virtual ~WaterKinematics() = default;

  // Free-surface elevation at horizontal positions (x[i], y[i]) at time t.
  virtual void elevation(double t, std::span<const double> x, std::span<const double> y,
                         std::span<double> eta) const = 0;
  // Water velocity and acceleration (incident waves plus current) and dynamic pressure
  // (p - p_atm + rho g z, i.e. excluding hydrostatics) at points (x, y, z). Above the mean level
  // implementations apply their documented stretching; above the instantaneous surface values are
  // those at the surface.
  virtual void kinematics(double t, std::span<const double> x, std::span<const double> y,
                          std::span<const double> z, std::span<double> u, std::span<double> v,
                          std::span<double> w, std::span<double> ax, std::span<double> ay,
                          std::span<double> az, std::span<double> p_dyn) const = 0;

  // kinematics() plus elevation() at the same points (eta[i] at (x[i], y[i])). Implementations
  // that share work between the two (hydro::SeaState: one cos/sin per component and point)
  // override it; the default calls both.
  virtual void kinematics_with_elevation(double t, std::span<const double> x,
                                         std::span<const double> y, std::span<const double> z,
                                         std::span<double> u, std::span<double> v,
                                         std::span<double> w, std::span<double> ax,
                                         std::span<double> ay, std::span<double> az,
                                         std::span<double> p_dyn, std::span<double> eta) const {
    kinematics(t, x, y, z, u, v, w, ax, ay, az, p_dyn);
    elevation(t, x, y, eta);
  }

  virtual double water_density() const = 0;  // kg/m3
  virtual double gravity() const = 0;        // m/s2
  virtual double water_depth() const = 0;    // m; +infinity for deep water
  virtual Vec3 current() const = 0;          // uniform current velocity, m/s

  // Convenience single-point forms.
  double elevation_at(double t, double x, double y) const {
    double e = 0.0;
    elevation(t, std::span<const double>(&x, 1), std::span<const double>(&y, 1),
              std::span<double>(&e, 1));
    return e;
  }
};

}  // namespace icesim::core
