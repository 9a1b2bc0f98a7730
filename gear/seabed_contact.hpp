#pragma once
// Flat-seabed contact for cable nodes: a linear spring-damper normal reaction acting on the
// node's contact patch (diameter x tributary length), and Coulomb friction regularised by a
// velocity scale so that the force is smooth (MoorDyn's seabed model, Hall 2017 user guide).
#include <cmath>
#include <string>

namespace icesim::gear {

struct SeabedParams {
  bool enabled = true;
  double z_m = std::nan("");            // seabed level; NaN: at -water_depth (none if infinite)
  double stiffness_pa_m = 3.0e6;        // normal pressure per metre of penetration
  double damping_pa_s_m = 3.0e4;        // normal pressure per m/s of penetration rate
  double friction_coefficient = 0.0;    // Coulomb mu
  double friction_velocity_m_s = 0.01;  // regularisation: full friction above this slip speed

  void validate(const std::string& key) const;
};

struct SeabedForce {
  double fx = 0.0, fy = 0.0, fz = 0.0;
};

// Penetration over which the normal damping grows from zero (see seabed_force).
inline constexpr double kSeabedDampingRamp_m = 1e-4;

// Force on one node at height z with velocity v; area_m2 is diameter x tributary length.
inline SeabedForce seabed_force(const SeabedParams& p, double bed_z, double area_m2, double z,
                                double vx, double vy, double vz) {
  SeabedForce f;
  const double pen = bed_z - z;
  if (pen <= 0.0) return f;
  // Normal: spring-damper on the penetration, never pulling the node down (no adhesion). The
  // damping grows from zero over the first kDampingRamp_m of penetration, so the force is
  // continuous at first contact (the idea of Hunt & Crossley 1975, damping proportional to
  // penetration), which the Newton iteration of the IMEX methods needs.
  constexpr double kDampingRamp_m = kSeabedDampingRamp_m;
  const double ramp = std::fmin(1.0, pen / kDampingRamp_m);
  f.fz = std::fmax(0.0, area_m2 * (p.stiffness_pa_m * pen - ramp * p.damping_pa_s_m * vz));
  if (p.friction_coefficient > 0.0) {
    // Regularised Coulomb: F = -mu N v / sqrt(|v|^2 + v_reg^2), which tends to -mu N v/|v|.
    const double s =
        std::sqrt(vx * vx + vy * vy + p.friction_velocity_m_s * p.friction_velocity_m_s);
    const double k = -p.friction_coefficient * f.fz / s;
    f.fx = k * vx;
    f.fy = k * vy;
  }
  return f;
}

// Exact derivatives of seabed_force with respect to the node's position (dfdx, only through z)
// and velocity (dfdv), row-major 3x3: d f_r / d x_c at [3 r + c]. Zero where the force is zero.
inline void seabed_force_jacobian(const SeabedParams& p, double bed_z, double area_m2, double z,
                                  double vx, double vy, double vz, double dfdx[9], double dfdv[9]) {
  for (int k = 0; k < 9; ++k) dfdx[k] = dfdv[k] = 0.0;
  const double pen = bed_z - z;
  if (pen <= 0.0) return;
  const double ramp = std::fmin(1.0, pen / kSeabedDampingRamp_m);
  const double fz = area_m2 * (p.stiffness_pa_m * pen - ramp * p.damping_pa_s_m * vz);
  if (fz <= 0.0) return;
  // d pen / dz = -1; d ramp / d pen = 1 / ramp length below it.
  const double dramp = pen < kSeabedDampingRamp_m ? 1.0 / kSeabedDampingRamp_m : 0.0;
  const double dfz_dz = area_m2 * (-p.stiffness_pa_m + dramp * p.damping_pa_s_m * vz);
  const double dfz_dvz = -area_m2 * ramp * p.damping_pa_s_m;
  dfdx[8] = dfz_dz;
  dfdv[8] = dfz_dvz;
  if (p.friction_coefficient > 0.0) {
    // f_h = -mu fz v_h / s, s = sqrt(vx^2 + vy^2 + v_reg^2).
    const double mu = p.friction_coefficient;
    const double s =
        std::sqrt(vx * vx + vy * vy + p.friction_velocity_m_s * p.friction_velocity_m_s);
    const double s3 = s * s * s;
    const double vh[2] = {vx, vy};
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c)
        dfdv[3 * r + c] = -mu * fz * ((r == c ? 1.0 / s : 0.0) - vh[r] * vh[c] / s3);
      dfdv[3 * r + 2] = -mu * vh[r] / s * dfz_dvz;
      dfdx[3 * r + 2] = -mu * vh[r] / s * dfz_dz;
    }
  }
}

}  // namespace icesim::gear
