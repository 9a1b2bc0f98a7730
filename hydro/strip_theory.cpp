#include "hydro/strip_theory.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace icesim::hydro {
namespace {

using Cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
const Cd kI(0.0, 1.0);

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One rigid-body mode in the strip description (STF 1970, section 3): the sectional displacement
// is alpha(xi) eta in the 2-D mode `sec` (2 sway, 3 heave, 4 roll); the body-boundary condition
// with speed adds (U/(i w)) beta; the generalised force weights the sectional force by gamma(xi).
struct Mode {
  int dof;      // 1..6
  int sec;      // 2, 3, 4
  int alpha;    // 0: 1, 1: +xi, -1: -xi
  double beta;  // 0, +1 (pitch), -1 (yaw)
};
// heave: 1; pitch: -xi, beta +1 (w = -i w xi + U); sway: 1; roll: 1; yaw: +xi, beta -1.
constexpr Mode kModes[5] = {
    {2, 2, 0, 0.0}, {3, 3, 0, 0.0}, {4, 4, 0, 0.0}, {5, 3, -1, 1.0}, {6, 2, 1, -1.0}};

double weight(int alpha, double xi) { return alpha == 0 ? 1.0 : alpha * xi; }
double weight_dx(int alpha) { return alpha == 0 ? 0.0 : static_cast<double>(alpha); }

struct StationData {
  double xi = 0.0;  // x - x_ref
  double w = 0.0;   // trapezoid weight
  std::unique_ptr<FrankCloseFit> solver;
  SubmergedSection section;
};

// tau_pq = a_pq - i b_pq / w for the sectional pair (p, q), p, q in {2, 3, 4}.
Cd tau(const SectionCoefficients2d& c, int p, int q, double w) {
  if (p == 3 && q == 3) return Cd(c.a33, -c.b33 / w);
  if (p == 2 && q == 2) return Cd(c.a22, -c.b22 / w);
  if (p == 4 && q == 4) return Cd(c.a44, -c.b44 / w);
  if ((p == 2 && q == 4) || (p == 4 && q == 2)) return Cd(c.a24, -c.b24 / w);
  return 0.0;
}

// Z_jk = A_jk - i B_jk / w from the STF operator form: the force on j per unit motion of k is
//   rho i w int gamma_j (i w - U d/dx)[(alpha_k + U/(i w) beta_k) t_{pq}] dx,   rho t = -tau,
// integrated by parts so the end values appear explicitly (STF 1970 eqs. 20-26 and Table 1 incl.
// the transom terms). Coupling between the vertical and lateral sets vanishes by symmetry.
void assemble_radiation(const std::vector<StationData>& st,
                        const std::vector<SectionCoefficients2d>& co, double w, double u,
                        bool transom, core::Mat6& a, core::Mat6& b) {
  a.setZero();
  b.setZero();
  for (const Mode& j : kModes) {
    for (const Mode& k : kModes) {
      const bool vj = j.sec == 3, vk = k.sec == 3;
      if (vj != vk) continue;
      Cd z = 0.0;
      auto g = [&](std::size_t i) { return weight(k.alpha, st[i].xi) + u / (kI * w) * k.beta; };
      for (std::size_t i = 0; i < st.size(); ++i) {
        const Cd t = tau(co[i], j.sec, k.sec, w);
        z += st[i].w * (weight(j.alpha, st[i].xi) - kI * u / w * weight_dx(j.alpha)) * g(i) * t;
      }
      if (transom) {
        const std::size_t f = st.size() - 1;
        const Cd end_f = weight(j.alpha, st[f].xi) * g(f) * tau(co[f], j.sec, k.sec, w);
        const Cd end_a = weight(j.alpha, st[0].xi) * g(0) * tau(co[0], j.sec, k.sec, w);
        z += kI * u / w * (end_f - end_a);
      }
      a(j.dof - 1, k.dof - 1) = z.real();
      b(j.dof - 1, k.dof - 1) = -w * z.imag();
    }
  }
}

void assemble_infinite(const std::vector<StationData>& st,
                       const std::vector<SectionCoefficients2d>& co, double u, bool transom,
                       core::Mat6& a, core::Mat6& b) {
  a.setZero();
  b.setZero();
  for (const Mode& j : kModes) {
    for (const Mode& k : kModes) {
      if ((j.sec == 3) != (k.sec == 3)) continue;
      double sa = 0.0, sb = 0.0;
      for (std::size_t i = 0; i < st.size(); ++i) {
        const double t = tau(co[i], j.sec, k.sec, 1.0).real();
        const double gj = weight(j.alpha, st[i].xi), ak = weight(k.alpha, st[i].xi);
        sa += st[i].w * gj * ak * t;
        sb += st[i].w * (gj * k.beta + weight_dx(j.alpha) * ak) * t;
      }
      if (transom) {
        const std::size_t f = st.size() - 1;
        auto end = [&](std::size_t i) {
          return weight(j.alpha, st[i].xi) * weight(k.alpha, st[i].xi) *
                 tau(co[i], j.sec, k.sec, 1.0).real();
        };
        sb -= end(f) - end(0);
      }
      // Limit of assemble_radiation as w -> infinity (b_2D -> 0): A = int gamma alpha a_inf and
      // B = U [int (gamma beta + gamma' alpha) a_inf - (gamma alpha a_inf) at the ends].
      a(j.dof - 1, k.dof - 1) = sa;
      b(j.dof - 1, k.dof - 1) = u * sb;
    }
  }
}

}  // namespace

double prolate_spheroid_k1(double a, double b) {
  if (!(a > 0.0 && b > 0.0)) return 0.0;
  if (b >= a) return 0.5;  // sphere limit
  const double e = std::sqrt(1.0 - (b / a) * (b / a));
  // Lamb 1932, section 373: alpha0 = 2(1-e^2)/e^3 (artanh(e) - e), k1 = alpha0 / (2 - alpha0).
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (std::atanh(e) - e);
  return alpha0 / (2.0 - alpha0);
}

void StripTheoryParams::validate() const {
  if (!std::isfinite(forward_speed_m_s) || forward_speed_m_s < 0.0)
    throw core::InputError("strip.forward_speed_m_s: expected a number >= 0, got " +
                           num(forward_speed_m_s));
  if (frequencies_rad_s.empty())
    throw core::InputError("strip.frequencies_rad_s: expected at least one frequency");
  for (double w : frequencies_rad_s)
    if (!(w > 0.0) || !std::isfinite(w))
      throw core::InputError("strip.frequencies_rad_s: expected positive frequencies, got " +
                             num(w));
  for (double h : headings_rad)
    if (!std::isfinite(h))
      throw core::InputError("strip.headings_rad: expected finite angles, got " + num(h));
  if (!std::isnan(reference_x_m) && !std::isfinite(reference_x_m))
    throw core::InputError("strip.reference_x_m: expected a finite number, got " +
                           num(reference_x_m));
  frank.validate();
}

StripTheoryResult run_strip_theory(const BodyPlan& plan, const LoadingCondition& load,
                                   const StripTheoryParams& p) {
  plan.validate();
  load.validate();
  p.validate();
  const double rho = load.water_density_kg_m3, g = load.gravity_m_s2, u = p.forward_speed_m_s;
  const double lpp = plan.length_m();
  StripTheoryResult r;
  r.hydrostatics = hull_hydrostatics(plan, load);
  const HullHydrostatics& hs = r.hydrostatics;
  const double volume = hs.volume_m3;
  r.mass_kg = load.mass_kg > 0.0 ? load.mass_kg : rho * volume;
  r.forward_speed_m_s = u;
  const double m = r.mass_kg;
  const double lcg = std::isnan(load.lcg_m) ? hs.lcb_m : load.lcg_m;
  const double x_ref = std::isnan(p.reference_x_m) ? lcg : p.reference_x_m;
  const double z_ref = load.draught_at(x_ref, lpp);
  r.reference_point_m = core::Vec3(x_ref, 0.0, z_ref);

  // Deep-water Green function: require depth > half the longest wavelength (kh > pi).
  if (std::isfinite(load.water_depth_m)) {
    for (double w : p.frequencies_rad_s) {
      const double lambda = 2.0 * kPi * g / (w * w);
      if (load.water_depth_m < 0.5 * lambda)
        throw core::InputError(
            "loading.water_depth_m: strip theory uses deep-water Green functions; depth " +
            num(load.water_depth_m) + " m is less than half the wavelength " + num(lambda) +
            " m at " + num(w) + " rad/s");
    }
  }

  // Stations: local draught, submerged half contour, one Frank solver each.
  const std::size_t ns = plan.stations.size();
  std::vector<StationData> st(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    const Station& s = plan.stations[i];
    st[i].xi = s.x_m - x_ref;
    const double left = i > 0 ? s.x_m - plan.stations[i - 1].x_m : 0.0;
    const double right = i + 1 < ns ? plan.stations[i + 1].x_m - s.x_m : 0.0;
    st[i].w = 0.5 * (left + right);  // trapezoidal rule
    st[i].section = submerged_section(s, load.draught_at(s.x_m, lpp));
    if (st[i].section.area_m2 > 1e-9 * lpp * lpp && st[i].section.y_m.size() >= 2)
      st[i].solver = std::make_unique<FrankCloseFit>(st[i].section.y_m, st[i].section.z_m, p.frank);
  }

  // Rigid-body mass about the reference point (e.g. Fossen 2011, "Handbook of marine craft
  // hydrodynamics and motion control", eq. 3.44).
  const double beam = 2.0 * hs.max_half_breadth_m;
  const double kxx =
      std::isnan(load.roll_radius_of_gyration_m) ? 0.35 * beam : load.roll_radius_of_gyration_m;
  const double kyy =
      std::isnan(load.pitch_radius_of_gyration_m) ? 0.25 * lpp : load.pitch_radius_of_gyration_m;
  const double kzz =
      std::isnan(load.yaw_radius_of_gyration_m) ? 0.25 * lpp : load.yaw_radius_of_gyration_m;
  const core::Vec3 rg(lcg - x_ref, 0.0, load.kg_m - z_ref);
  core::Mat3 skew;
  skew << 0, -rg.z(), rg.y(), rg.z(), 0, -rg.x(), -rg.y(), rg.x(), 0;
  const core::Mat3 ig = core::Vec3(m * kxx * kxx, m * kyy * kyy, m * kzz * kzz).asDiagonal();
  r.mass.setZero();
  r.mass.topLeftCorner<3, 3>() = m * core::Mat3::Identity();
  r.mass.topRightCorner<3, 3>() = -m * skew;
  r.mass.bottomLeftCorner<3, 3>() = m * skew;
  r.mass.bottomRightCorner<3, 3>() =
      ig + m * (rg.squaredNorm() * core::Mat3::Identity() - rg * rg.transpose());

  // Hydrostatic restoring about the reference point (WAMIT convention for C44, C55, e.g. Newman
  // 1977 "Marine Hydrodynamics" section 6.16): C33 = rho g Awp, C35 = -rho g int 2 b xi dx,
  // C44 = rho g (I_T + V z_B) - m g z_G, C55 = rho g (int 2 b xi^2 dx + V z_B) - m g z_G.
  double first = 0.0, second = 0.0;
  for (const StationData& s : st) {
    const double b2 = 2.0 * s.section.waterline_half_breadth_m;
    first += s.w * b2 * s.xi;
    second += s.w * b2 * s.xi * s.xi;
  }
  const double zb = hs.kb_m - z_ref, zg = load.kg_m - z_ref;
  r.restoring.setZero();
  r.restoring(2, 2) = rho * g * hs.waterplane_area_m2;
  r.restoring(2, 4) = r.restoring(4, 2) = -rho * g * first;
  r.restoring(3, 3) = rho * g * (hs.waterplane_it_m4 + volume * zb) - m * g * zg;
  r.restoring(4, 4) = rho * g * (second + volume * zb) - m * g * zg;

  // Surge: Lamb's k1 of the spheroid of length Lpp and the double body's equivalent diameter
  // sqrt(B * 2T); no surge wave damping (documented approximation).
  double tmax = 0.0;
  for (const StationData& s : st)
    if (!s.section.z_m.empty()) tmax = std::max(tmax, -s.section.z_m.front());
  r.surge_added_mass_coefficient =
      prolate_spheroid_k1(0.5 * lpp, 0.5 * std::sqrt(beam * 2.0 * tmax));
  const double a11 = r.surge_added_mass_coefficient * rho * volume;

  const int nw = static_cast<int>(p.frequencies_rad_s.size());
  const int nh = static_cast<int>(p.headings_rad.size());
  r.frequencies_rad_s = Eigen::Map<const Eigen::VectorXd>(p.frequencies_rad_s.data(), nw);
  r.headings_rad = Eigen::Map<const Eigen::VectorXd>(p.headings_rad.data(), nh);
  r.encounter_frequencies_rad_s.resize(nw, nh);
  r.added_mass.resize(nw);
  r.damping.resize(nw);
  r.excitation.assign(nh, ComplexMatrix6X::Zero(6, nw));
  r.rao.assign(nh, ComplexMatrix6X::Zero(6, nw));

  std::vector<SectionCoefficients2d> co(ns);
  auto solve_all = [&](double w) {
    for (std::size_t i = 0; i < ns; ++i)
      co[i] = st[i].solver ? st[i].solver->solve(w, rho, g) : SectionCoefficients2d{};
  };
  // Infinite frequency.
  for (std::size_t i = 0; i < ns; ++i)
    co[i] = st[i].solver ? st[i].solver->solve_infinite_frequency(rho) : SectionCoefficients2d{};
  assemble_infinite(st, co, u, p.transom_terms, r.added_mass_infinite, r.damping_infinite);
  r.added_mass_infinite(0, 0) = a11;

  for (int iw = 0; iw < nw; ++iw) {
    const double w = p.frequencies_rad_s[iw];
    solve_all(w);
    assemble_radiation(st, co, w, u, p.transom_terms, r.added_mass[iw], r.damping[iw]);
    r.added_mass[iw](0, 0) = a11;
    for (int ih = 0; ih < nh; ++ih) {
      const double beta = p.headings_rad[ih];
      const double k = w * w / g;                    // deep-water wave number of the wave frequency
      const double we = w - k * u * std::cos(beta);  // encounter frequency (STF eq. 1)
      r.encounter_frequencies_rad_s(iw, ih) = we;
      if (!(we > 1e-6 * w)) {  // waves overtaking the ship or standing still relative to it
        r.excitation[ih].col(iw).setConstant(Cd(std::nan(""), std::nan("")));
        r.rao[ih].col(iw).setConstant(Cd(std::nan(""), std::nan("")));
        continue;
      }
      if (u != 0.0) solve_all(we);  // radiation potentials at the encounter frequency
      core::Mat6 ae, be;
      assemble_radiation(st, co, we, u, p.transom_terms, ae, be);
      ae(0, 0) = a11;
      // Sectional Froude-Krylov f and diffraction H = int phi_D n dl = -int psi d(phi_I)/dn dl (2-D
      // Haskind relation, STF eqs. 36-38), per unit wave amplitude; phi_I = (i g/w) e^{kz}
      // e^{-ik(xi cos b + y sin b)}, p_I = rho g e^{kz} e^{-ik(...)}.
      const double cb = std::cos(beta), sb = std::sin(beta);
      std::vector<Eigen::Vector3cd> fk(ns, Eigen::Vector3cd::Zero()),
          hd(ns, Eigen::Vector3cd::Zero());
      std::vector<Cd> surge(ns, 0.0);
      for (std::size_t i = 0; i < ns; ++i) {
        if (!st[i].solver) continue;
        const FrankCloseFit& s = *st[i].solver;
        const Cd phase_x = std::exp(-kI * k * st[i].xi * cb);
        for (int q = 0; q < s.panel_count(); ++q) {
          for (int side = 0; side < 2; ++side) {
            const double sy = side == 0 ? 1.0 : -1.0;  // port mirror
            const double y = sy * s.mid_y()(q), z = s.mid_z()(q), ny = sy * s.normal_y()(q),
                         nz = s.normal_z()(q);
            const double dl = s.length()(q);
            const double n4 = y * nz - z * ny;
            const Cd e = std::exp(k * z) * phase_x * std::exp(-kI * k * y * sb);
            const Cd dphi_dn = kI * g / w * e * (k * nz - kI * k * sb * ny);
            const Cd psi2 = sy * s.potential(2)(q), psi3 = s.potential(3)(q),
                     psi4 = sy * s.potential(4)(q);
            fk[i] += -rho * g * e * dl * Eigen::Vector3cd(ny, nz, n4);
            hd[i] += -dphi_dn * dl * Eigen::Vector3cd(psi2, psi3, psi4);
            // Surge Froude-Krylov by Gauss: int_A e^{kz} e^{-iky sb} dA = contour sum of
            // (e^{kz} - 1)/k e^{-iky sb} n_z dl (the waterline adds nothing).
            surge[i] += std::expm1(k * z) / k * phase_x * std::exp(-kI * k * y * sb) * nz * dl;
          }
        }
      }
      Eigen::Matrix<Cd, 6, 1> f = Eigen::Matrix<Cd, 6, 1>::Zero();
      for (const Mode& j : kModes) {
        const int c = j.sec - 2;  // 0, 1, 2 for sway, heave, roll
        Cd sum = 0.0;
        for (std::size_t i = 0; i < ns; ++i) {
          const double gj = weight(j.alpha, st[i].xi);
          sum += st[i].w * (gj * (fk[i](c) + rho * kI * we * hd[i](c)) +
                            rho * u * weight_dx(j.alpha) * hd[i](c));
        }
        if (p.transom_terms) {
          const std::size_t fwd = ns - 1;
          sum -= rho * u *
                 (weight(j.alpha, st[fwd].xi) * hd[fwd](c) - weight(j.alpha, st[0].xi) * hd[0](c));
        }
        f(j.dof - 1) = sum;
      }
      Cd f1 = 0.0;
      for (std::size_t i = 0; i < ns; ++i) f1 += st[i].w * kI * k * cb * rho * g * surge[i];
      // Long-wave diffraction correction of surge (G. I. Taylor: F = (1 + k1) F_FK).
      f(0) = (1.0 + r.surge_added_mass_coefficient) * f1;
      r.excitation[ih].col(iw) = f;
      // RAO: [-w_e^2 (M + A) + i w_e B + C] x = F.
      const Eigen::Matrix<Cd, 6, 6> h =
          (-we * we * (r.mass + ae) + r.restoring).cast<Cd>() + kI * we * be.cast<Cd>();
      r.rao[ih].col(iw) = h.fullPivLu().solve(f);
    }
  }
  return r;
}

}  // namespace icesim::hydro
