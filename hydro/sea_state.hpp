#pragma once
// The incident sea: linear (Airy) superposition of wave components plus a uniform current.
//
// Component i, with psi = k (x cos theta + y sin theta) - omega t + phi, depth h, z up from the
// mean level (Airy; DNV-RP-C205 sec. 3.2.2, Table 3-1):
//   eta   = a cos psi
//   u_h   = a omega cosh k(z+h) / sinh kh  cos psi        (along the travel direction)
//   w     = a omega sinh k(z+h) / sinh kh  sin psi
//   du_h/dt = a omega^2 cosh k(z+h) / sinh kh  sin psi,   dw/dt = -a omega^2 sinh../sinh kh cos psi
//   p_dyn = rho g a cosh k(z+h) / cosh kh  cos psi         (p - p_atm + rho g z)
// Deep water (h = inf) replaces each depth ratio by exp(k z). Accelerations are the local ones
// (d/dt at a fixed point), consistent with linear theory; the uniform current adds to the
// velocity only.
//
// Stretching (default Wheeler 1970, J. Petrol. Tech. 22): a point at z below the instantaneous
// surface eta is evaluated at z' = h (z - eta) / (h + eta) (deep water: z' = z - eta), which maps
// the wetted column [-h, eta] onto [-h, 0]; so crests and troughs see the mean-level kinematics
// at their surface and p_dyn = rho g eta there (zero total pressure at the surface). Stretching
// `none` evaluates the Airy expressions at z itself (the linear extrapolation above z = 0).
// Above the instantaneous surface both return the values at the surface; below the seabed the
// values at the seabed.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "core/water_kinematics.hpp"
#include "hydro/wave_components.hpp"
#include "hydro/wave_realisation.hpp"
#include "hydro/wave_spectrum.hpp"

namespace icesim::hydro {

enum class Stretching { wheeler, none };

struct SeaEnvironment {
  double depth_m = std::numeric_limits<double>::infinity();  // water.depth; inf = deep
  double density_kg_m3 = 1025.0;                             // water.density
  double gravity_m_s2 = 9.80665;                             // water.gravity
  core::Vec3 current_m_s = core::Vec3::Zero();               // current.velocity
  Stretching stretching = Stretching::wheeler;               // waves.stretching

  void validate() const;  // throws core::InputError naming the key
};

// Outputs of SeaState::surface_patch, one entry per point.
// With the optional per-point, per-component weights (index point * components + component;
// empty = 1) the elevation and the averaged acceleration fax.. take area_weight, the slope and the
// a_z gradient slope_weight (the floe's waterplane averages; hydro/floe_hydrodynamics).
struct PatchKinematics {
  std::span<double> eta, eta_x, eta_y;    // elevation and its gradient at (x, y), weighted
  std::span<double> u, v, w, ax, ay, az;  // at (x, y, z), stretched as kinematics(), unweighted
  std::span<double> fax, fay, faz;        // the acceleration again, weighted by area_weight
  std::span<double> daz_dx, daz_dy;       // horizontal gradient of az, weighted by slope_weight
  std::span<const double> area_weight, slope_weight;
};

// Water kinematics at one point (the single-point form of SeaState::kinematics).
struct PointKinematics {
  core::Vec3 velocity_m_s = core::Vec3::Zero();
  core::Vec3 acceleration_m_s2 = core::Vec3::Zero();
  double dynamic_pressure_pa = 0.0;
};

class SeaState final : public core::WaterKinematics {
 public:
  // Calm water: no waves, optional current.
  explicit SeaState(const SeaEnvironment& env);
  // A seeded JONSWAP/PM realisation (see wave_realisation.hpp).
  SeaState(const WaveSpectrumParams& spectrum, const RealisationParams& realisation,
           const SeaEnvironment& env);
  // An explicit component list (k must satisfy the dispersion relation for env's depth; it is
  // used as given).
  SeaState(WaveComponents components, const SeaEnvironment& env);

  void elevation(double t, std::span<const double> x, std::span<const double> y,
                 std::span<double> eta) const override;
  void kinematics(double t, std::span<const double> x, std::span<const double> y,
                  std::span<const double> z, std::span<double> u, std::span<double> v,
                  std::span<double> w, std::span<double> ax, std::span<double> ay,
                  std::span<double> az, std::span<double> p_dyn) const override;
  // kinematics() and elevation() at the same points in one pass (each component's cos/sin once).
  void kinematics_with_elevation(double t, std::span<const double> x, std::span<const double> y,
                                 std::span<const double> z, std::span<double> u,
                                 std::span<double> v, std::span<double> w, std::span<double> ax,
                                 std::span<double> ay, std::span<double> az,
                                 std::span<double> p_dyn, std::span<double> eta) const override;

  double water_density() const override { return env_.density_kg_m3; }
  double gravity() const override { return env_.gravity_m_s2; }
  double water_depth() const override { return env_.depth_m; }
  core::Vec3 current() const override { return env_.current_m_s; }

  PointKinematics kinematics_at(double t, const core::Vec3& point) const;
  // The small-floe batch (hydro/floe_hydrodynamics, model local_plane): per point the surface
  // elevation and slope above it and the velocity, acceleration and vertical-acceleration gradient
  // at it, from one cos/sin pair per component and point (cached between the elevation pass that
  // stretching needs and the kinematics pass). Allocates only when a thread first needs a larger
  // cache.
  void surface_patch(double t, std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, const PatchKinematics& out) const;
  const WaveComponents& components() const { return components_; }
  Stretching stretching() const { return env_.stretching; }

 private:
  void precompute();
  double eta_at(double t, double x, double y) const;
  template <bool Deep>
  void kinematics_chunks(double t, std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, std::span<double> u, std::span<double> v,
                         std::span<double> w, std::span<double> ax, std::span<double> ay,
                         std::span<double> az, std::span<double> p_dyn,
                         std::span<double> eta_out) const;

  template <bool Deep>
  void surface_patch_chunks(double t, std::span<const double> x, std::span<const double> y,
                            std::span<const double> z, const PatchKinematics& out) const;

  SeaEnvironment env_;
  WaveComponents components_;
  // Structure-of-arrays per component, filled once by precompute().
  std::vector<double> kx_, ky_, k_, omega_, phase_, cos_dir_, sin_dir_;
  std::vector<double> a_, a_omega_, a_omega2_, rho_g_a_;
  std::vector<double> inv_sinh_, inv_cosh_;  // 1/(1 - e^-2kh), 1/(1 + e^-2kh)
  std::vector<double> exp_2kh_;              // e^-2kh (0 in deep water)
  double amplitude_sum_ = 0.0;               // bound on |eta|
};

}  // namespace icesim::hydro
