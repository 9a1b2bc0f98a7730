#include "hydro/hydro_database.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

std::string pair_name(int i, int j) {
  std::ostringstream s;  // (not operator+: GCC 12 -Wrestrict false positive)
  s << '(' << i + 1 << ',' << j + 1 << ')';
  return s.str();
}

void check_matrix(const core::Mat6& m, const std::string& name, bool symmetric, double tol) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (!std::isfinite(m(i, j))) {
        throw core::InputError(name + pair_name(i, j) + ": expected a finite number, got " +
                               std::to_string(m(i, j)));
      }
    }
  }
  if (!symmetric) return;
  const double largest = m.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      const double scale =
          std::max(std::sqrt(std::abs(m(i, i) * m(j, j))), 1e-6 * largest) + 1e-300;
      if (std::abs(m(i, j) - m(j, i)) > tol * scale) {
        std::ostringstream s;
        s << name << pair_name(i, j) << ": expected a symmetric matrix, got " << m(i, j) << " and "
          << m(j, i) << " at " << pair_name(j, i);
        throw core::InputError(s.str());
      }
    }
  }
}

}  // namespace

void HydroDatabase::set_headings(std::vector<double> headings_rad) {
  heading_rad = std::move(headings_rad);
  excitation.assign(6 * num_frequencies() * num_headings(), {0.0, 0.0});
}

std::vector<double> HydroDatabase::damping_curve(int i, int j) const {
  std::vector<double> v(num_frequencies());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = radiation_damping[k](i, j);
  return v;
}

std::vector<double> HydroDatabase::added_mass_curve(int i, int j) const {
  std::vector<double> v(num_frequencies());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = added_mass[k](i, j);
  return v;
}

const RadiationPairModel* HydroDatabase::find_radiation_model(int i, int j) const {
  for (const auto& m : radiation_models) {
    if (m.force_dof == i && m.velocity_dof == j) return &m;
  }
  return nullptr;
}

void HydroDatabase::validate(const std::string& where, double symmetry_tolerance) const {
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || std::isnan(v)) {
      throw core::InputError(where + "." + key + ": expected a positive number, got " +
                             std::to_string(v));
    }
  };
  positive(rho_kg_m3, "rho");
  positive(g_m_s2, "g");
  positive(length_scale_m, "L");
  positive(water_depth_m, "water_depth");  // infinity allowed (deep water)
  if (!std::isfinite(forward_speed_m_s) || forward_speed_m_s < 0.0) {
    throw core::InputError(where + ".forward_speed: expected a finite speed >= 0 m/s, got " +
                           std::to_string(forward_speed_m_s));
  }
  // At forward speed the radiation coefficients are not symmetric (STF 1970, Table 1).
  const bool symmetric_radiation = forward_speed_m_s == 0.0;
  if (!std::isfinite(rho_kg_m3) || !std::isfinite(g_m_s2) || !std::isfinite(length_scale_m)) {
    throw core::InputError(where + ": rho, g and L must be finite");
  }
  for (std::size_t k = 0; k < omega_rad_s.size(); ++k) {
    const double w = omega_rad_s[k];
    if (!std::isfinite(w) || !(w > 0.0)) {
      throw core::InputError(where + ".w[" + std::to_string(k) +
                             "]: expected a positive finite frequency, got " + std::to_string(w));
    }
    if (k > 0 && !(w > omega_rad_s[k - 1])) {
      std::ostringstream s;
      s << where << ".w[" << k << "]: expected strictly ascending frequencies, got " << w
        << " rad/s after " << omega_rad_s[k - 1] << " rad/s";
      throw core::InputError(s.str());
    }
  }
  const std::size_t nw = num_frequencies();
  if (added_mass.size() != nw || radiation_damping.size() != nw) {
    throw core::InputError(where + ": expected " + std::to_string(nw) +
                           " added-mass and damping matrices (one per frequency), got " +
                           std::to_string(added_mass.size()) + " and " +
                           std::to_string(radiation_damping.size()));
  }
  for (std::size_t k = 0; k < nw; ++k) {
    check_matrix(added_mass[k], where + ".added_mass[" + std::to_string(k) + "]",
                 symmetric_radiation, symmetry_tolerance);
    check_matrix(radiation_damping[k], where + ".radiation_damping[" + std::to_string(k) + "]",
                 symmetric_radiation, symmetry_tolerance);
  }
  if (has_added_mass_inf) {
    check_matrix(added_mass_inf, where + ".added_mass_inf", true, symmetry_tolerance);
  }
  if (has_added_mass_zero) {
    check_matrix(added_mass_zero, where + ".added_mass_zero", true, symmetry_tolerance);
  }
  if (has_hydrostatic_stiffness) {
    // C is not symmetric in general (C_35 vs C_53 differ when the reference point is off the
    // waterplane centre; WAMIT User Manual, hydrostatics output), so only finiteness is required.
    check_matrix(hydrostatic_stiffness, where + ".hydrostatic_stiffness", false, 0.0);
  }
  for (std::size_t k = 0; k < heading_rad.size(); ++k) {
    if (!std::isfinite(heading_rad[k]) || (k > 0 && !(heading_rad[k] > heading_rad[k - 1]))) {
      throw core::InputError(where + ".wave_dir[" + std::to_string(k) +
                             "]: expected strictly ascending finite headings");
    }
  }
  if (excitation.size() != 6 * nw * num_headings()) {
    throw core::InputError(where + ".excitation: expected 6 x " + std::to_string(nw) + " x " +
                           std::to_string(num_headings()) + " values, got " +
                           std::to_string(excitation.size()));
  }
  for (std::size_t k = 0; k < excitation.size(); ++k) {
    if (!std::isfinite(excitation[k].real()) || !std::isfinite(excitation[k].imag())) {
      throw core::InputError(where + ".excitation[" + std::to_string(k) + "]: not finite");
    }
  }
  for (std::size_t p = 0; p < radiation_models.size(); ++p) {
    const auto& m = radiation_models[p];
    const std::string name = where + ".state_space" + pair_name(m.force_dof, m.velocity_dof);
    m.validate(name);
    for (std::size_t q = 0; q < p; ++q) {
      if (radiation_models[q].force_dof == m.force_dof &&
          radiation_models[q].velocity_dof == m.velocity_dof) {
        throw core::InputError(name + ": more than one model for this DOF pair");
      }
    }
  }
}

}  // namespace icesim::hydro
