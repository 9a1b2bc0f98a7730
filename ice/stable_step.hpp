#pragma once
// Critical time step of explicit integration implied by the contact stiffness and the lightest
// floe, and the check that refuses a fixed step above it.
#include <string>

namespace icesim::ice {

struct StableStepParams {
  double safety_factor = 0.2;  // fraction of the critical step used (DEM practice: 0.1-0.3)
  void validate(const std::string& key = "integrator") const;
};

// dt_crit = (2 / w_n) (sqrt(1 + zeta^2) - zeta), w_n = sqrt(k / m_eff), zeta = c / (2 sqrt(k
// m_eff)) (central-difference stability limit with damping: Belytschko, Liu & Moran, Nonlinear
// Finite Elements for Continua and Structures, 2000, sec. 6.2 (stability of the central difference
// method with damping); undamped 2/w_n, Cundall & Strack 1979).
double critical_time_step_s(double stiffness_n_m, double effective_mass_kg,
                            double damping_n_s_m = 0.0);

// The limit for a field: the lightest floe against an equal floe (m_eff = m_min / 2, the smallest
// effective mass any pair can have), times the safety factor.
double stable_time_step_s(double stiffness_n_m, double lightest_floe_mass_kg, double damping_n_s_m,
                          const StableStepParams& params = {});

// Throws core::InputError naming key if step_s exceeds limit_s.
void require_stable_step(double step_s, double limit_s, const std::string& key = "integrator.step");

}  // namespace icesim::ice
