#include "hydro/strip_database.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "core/errors.hpp"

namespace icesim::hydro {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", rad * 180.0 / kPi);
  return buf;
}

// Returns the relative antisymmetric part of m; replaces m by its symmetric part if `apply`.
double symmetrise(core::Mat6& m, bool apply = true) {
  double worst = 0.0;
  const double largest = m.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      const double diff = std::abs(m(i, j) - m(j, i));
      if (diff == 0.0) continue;
      // Scale as HydroDatabase::validate does: sqrt(|m_ii m_jj|), or the largest entry.
      double scale = std::sqrt(std::abs(m(i, i) * m(j, j)));
      if (!(scale > 0.0)) scale = largest;
      worst = std::max(worst, 0.5 * diff / scale);
      if (apply) m(i, j) = m(j, i) = 0.5 * (m(i, j) + m(j, i));
    }
  }
  return worst;
}

}  // namespace

HydroDatabase strip_database(const StripTheoryResult& r, const LoadingCondition& load,
                             StripDatabaseReport* report) {
  const auto nw = static_cast<std::size_t>(r.frequencies_rad_s.size());
  const auto nh = static_cast<std::size_t>(r.headings_rad.size());
  if (nw == 0 || r.added_mass.size() != nw || r.damping.size() != nw || r.excitation.size() != nh)
    throw core::InputError("strip_database: the strip-theory result has inconsistent sizes");
  StripDatabaseReport rep;
  rep.reference_point_m = r.reference_point_m;
  for (std::size_t ih = 0; ih < nh; ++ih)
    for (std::size_t iw = 0; iw < nw; ++iw)
      if (std::abs(r.encounter_frequencies_rad_s(static_cast<Eigen::Index>(iw),
                                                 static_cast<Eigen::Index>(ih)) -
                   r.frequencies_rad_s(static_cast<Eigen::Index>(iw))) >
          1e-12 * r.frequencies_rad_s(static_cast<Eigen::Index>(iw)))
        rep.forward_speed = true;

  HydroDatabase db;
  db.rho_kg_m3 = load.water_density_kg_m3;
  db.g_m_s2 = load.gravity_m_s2;
  db.length_scale_m = 1.0;
  db.water_depth_m = load.water_depth_m;
  db.omega_rad_s.assign(r.frequencies_rad_s.data(), r.frequencies_rad_s.data() + nw);
  db.added_mass = r.added_mass;
  db.radiation_damping = r.damping;
  db.has_added_mass_inf = true;
  db.added_mass_inf = r.added_mass_infinite;
  // At zero speed A and B are symmetric up to round-off: store the symmetric parts. At forward
  // speed keep the full STF matrices (Table 1: A35 != A53, B35 != B53 through the U/w^2 terms).
  db.forward_speed_m_s = r.forward_speed_m_s;
  const bool keep_full = r.forward_speed_m_s > 0.0;
  for (core::Mat6& m : db.added_mass) {
    const double a = symmetrise(m, !keep_full);
    (keep_full ? rep.antisymmetry : rep.dropped_antisymmetry) =
        std::max(keep_full ? rep.antisymmetry : rep.dropped_antisymmetry, a);
  }
  for (core::Mat6& m : db.radiation_damping) {
    const double a = symmetrise(m, !keep_full);
    (keep_full ? rep.antisymmetry : rep.dropped_antisymmetry) =
        std::max(keep_full ? rep.antisymmetry : rep.dropped_antisymmetry, a);
  }
  // A(inf) has no speed terms (they vanish as 1/w^2): symmetric at any speed.
  rep.dropped_antisymmetry = std::max(rep.dropped_antisymmetry, symmetrise(db.added_mass_inf));
  rep.dropped_damping_infinite_max = r.damping_infinite.cwiseAbs().maxCoeff();

  // Headings ascending (the database requires it); the excitation columns follow.
  std::vector<std::size_t> order(nh);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return r.headings_rad(static_cast<Eigen::Index>(a)) <
           r.headings_rad(static_cast<Eigen::Index>(b));
  });
  std::vector<double> headings(nh);
  for (std::size_t k = 0; k < nh; ++k) {
    headings[k] = r.headings_rad(static_cast<Eigen::Index>(order[k]));
    if (k > 0 && !(headings[k] > headings[k - 1]))
      throw core::InputError("strip_database: heading " + deg(headings[k]) + " deg is given twice");
  }
  db.set_headings(headings);
  for (std::size_t k = 0; k < nh; ++k) {
    const ComplexMatrix6X& x = r.excitation[order[k]];
    for (int dof = 0; dof < 6; ++dof) {
      for (std::size_t iw = 0; iw < nw; ++iw) {
        const std::complex<double> v = x(dof, static_cast<Eigen::Index>(iw));
        if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
          throw core::InputError(
              "strip_database: no excitation at heading " + deg(headings[k]) + " deg and " +
              std::to_string(r.frequencies_rad_s(static_cast<Eigen::Index>(iw))) +
              " rad/s (following seas at speed: encounter frequency <= 0, outside strip theory)");
        db.excitation_at(dof, iw, k) = v;
      }
    }
  }
  db.has_hydrostatic_stiffness = true;
  db.hydrostatic_stiffness = r.restoring;
  db.validate("strip_database");
  if (report) *report = rep;
  return db;
}

}  // namespace icesim::hydro
