#include "hydro/frank_close_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "hydro/green_function_2d.hpp"

namespace icesim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// Gauss-Legendre nodes on [0, 1] by Newton iteration on P_n (Golub & Welsch would do as well).
void gauss_legendre01(int n, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-15) break;
    }
    x(i) = 0.5 * (1.0 - t);
    w(i) = 1.0 / ((1.0 - t * t) * dp * dp);  // = 0.5 * 2/((1-t^2) P'^2)
  }
}

// Antiderivative of (1/2) ln(x^2 + v^2) in x.
double log_antiderivative(double x, double v) {
  if (v == 0.0) return x == 0.0 ? 0.0 : 0.5 * x * std::log(x * x) - x;
  return 0.5 * x * std::log(x * x + v * v) - x + v * std::atan(x / v);
}

struct LogIntegral {
  double value = 0.0;  // int_seg ln|P - Q| ds
  double gy = 0.0;     // d/dy_P
  double gz = 0.0;     // d/dz_P
};

// Analytic integral of ln r over the straight segment A-B and its gradient in the field point
// (e.g. Hess & Smith 1964, Douglas report ES 40622, 2-D reduction). If self is true, P is the
// segment's midpoint and the limit is taken from the side of the unit normal (ny, nz).
LogIntegral log_segment(double py, double pz, double ay, double az, double by, double bz, bool self,
                        double ny, double nz) {
  const double dy = by - ay, dz = bz - az;
  const double len = std::hypot(dy, dz);
  const double ty = dy / len, tz = dz / len;
  double qy = -tz, qz = ty;  // a unit perpendicular
  if (self) {
    qy = ny;
    qz = nz;
  }
  const double u = (py - ay) * ty + (pz - az) * tz;
  double v = (py - ay) * qy + (pz - az) * qz;
  if (self) v = 0.0;
  LogIntegral out;
  out.value = log_antiderivative(len - u, v) - log_antiderivative(-u, v);
  const double ra2 = u * u + v * v;
  const double rb2 = (u - len) * (u - len) + v * v;
  const double d_du = 0.5 * std::log(ra2 / rb2);
  double d_dv = 0.0;
  if (self) {
    d_dv = kPi;  // the source sheet's jump, taken on the fluid side
  } else if (v != 0.0) {
    d_dv = std::atan((len - u) / v) + std::atan(u / v);
  }
  out.gy = d_du * ty + d_dv * qy;
  out.gz = d_du * tz + d_dv * qz;
  return out;
}

}  // namespace

void FrankParams::validate() const {
  if (hull_panels < 4)
    throw core::InputError("frank.hull_panels: expected an integer >= 4, got " +
                           std::to_string(hull_panels));
  if (lid_panels < -1)
    throw core::InputError(
        "frank.lid_panels: expected -1 (automatic), 0 or a positive integer, got " +
        std::to_string(lid_panels));
  if (gauss_points < 2 || gauss_points > 16)
    throw core::InputError("frank.gauss_points: expected an integer in [2, 16], got " +
                           std::to_string(gauss_points));
}

FrankCloseFit::FrankCloseFit(const std::vector<double>& y_m, const std::vector<double>& z_m,
                             FrankParams params)
    : params_(params) {
  params_.validate();
  if (y_m.size() != z_m.size() || y_m.size() < 2)
    throw core::InputError("section contour: expected at least two (y, z) points of equal count");
  std::vector<double> y(y_m), z(z_m);
  double scale = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i)
    scale = std::max({scale, std::abs(y[i]), std::abs(z[i])});
  const double tol = 1e-9 * std::max(scale, 1.0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] < -tol || z[i] > tol)
      throw core::InputError(
          "section contour: point " + std::to_string(i) +
          " expected y >= 0 and z <= 0 (starboard half below the waterline), got (" +
          std::to_string(y[i]) + ", " + std::to_string(z[i]) + ")");
  }
  if (std::abs(z.back()) > tol)
    throw core::InputError(
        "section contour: the last point must lie on the waterline z = 0, got z = " +
        std::to_string(z.back()));
  z.back() = 0.0;
  if (y.front() > tol) {  // flat bottom: start on the centreline
    y.insert(y.begin(), 0.0);
    z.insert(z.begin(), z.front());
  }
  // Drop repeated points.
  std::vector<double> yy{y[0]}, zz{z[0]};
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (std::hypot(y[i] - yy.back(), z[i] - zz.back()) > tol) {
      yy.push_back(y[i]);
      zz.push_back(z[i]);
    }
  }
  const int segs = static_cast<int>(yy.size()) - 1;
  if (segs < 1) throw core::InputError("section contour: the submerged contour has zero length");
  std::vector<double> seg_len(segs);
  double total = 0.0;
  for (int s = 0; s < segs; ++s) {
    seg_len[s] = std::hypot(yy[s + 1] - yy[s], zz[s + 1] - zz[s]);
    total += seg_len[s];
  }
  // Panels per segment proportional to length, at least one (keeps corners as panel ends).
  std::vector<int> per(segs, 1);
  int remaining = std::max(params_.hull_panels - segs, 0);
  std::vector<double> share(segs);
  for (int s = 0; s < segs; ++s) share[s] = seg_len[s] / total * params_.hull_panels - 1.0;
  while (remaining > 0) {
    const int best = static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
    ++per[best];
    share[best] -= 1.0;
    --remaining;
  }
  n_ = 0;
  for (int p : per) n_ += p;
  const double b = yy.back();
  if (params_.lid_panels < 0) {
    // Half the hull panel density is enough to remove the interior eigen-solutions.
    l_ = b > 0.0 ? std::max(2, static_cast<int>(std::lround(0.5 * b / (total / n_)))) : 0;
  } else {
    l_ = b > 0.0 ? params_.lid_panels : 0;
  }
  const int m = n_ + l_;
  ya_.resize(m);
  za_.resize(m);
  yb_.resize(m);
  zb_.resize(m);
  int k = 0;
  for (int s = 0; s < segs; ++s) {
    for (int q = 0; q < per[s]; ++q, ++k) {
      const double t0 = static_cast<double>(q) / per[s], t1 = static_cast<double>(q + 1) / per[s];
      ya_(k) = yy[s] + t0 * (yy[s + 1] - yy[s]);
      za_(k) = zz[s] + t0 * (zz[s + 1] - zz[s]);
      yb_(k) = yy[s] + t1 * (yy[s + 1] - yy[s]);
      zb_(k) = zz[s] + t1 * (zz[s + 1] - zz[s]);
    }
  }
  for (int q = 0; q < l_; ++q, ++k) {
    ya_(k) = b * q / l_;
    yb_(k) = b * (q + 1) / l_;
    za_(k) = 0.0;
    zb_(k) = 0.0;
  }
  mid_y_.resize(n_);
  mid_z_.resize(n_);
  nrm_y_.resize(n_);
  nrm_z_.resize(n_);
  len_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    mid_y_(i) = 0.5 * (ya_(i) + yb_(i));
    mid_z_(i) = 0.5 * (za_(i) + zb_(i));
    const double dy = yb_(i) - ya_(i), dz = zb_(i) - za_(i);
    len_(i) = std::hypot(dy, dz);
    // Walking from keel to waterline on starboard, the fluid lies to the right.
    nrm_y_(i) = dz / len_(i);
    nrm_z_(i) = -dy / len_(i);
  }
  gauss_legendre01(params_.gauss_points, gauss_x_, gauss_w_);
  gauss_legendre01(3, gauss_far_x_, gauss_far_w_);
  system_.resize(m, m);
  potential_matrix_.resize(n_, m);
  rhs_.resize(m, 2);
  sigma_.resize(m, 2);
  phi2_.resize(n_);
  phi3_.resize(n_);
  phi4_.resize(n_);
  precompute_logs();
}

const Eigen::VectorXcd& FrankCloseFit::potential(int mode) const {
  switch (mode) {
    case 2:
      return phi2_;
    case 3:
      return phi3_;
    case 4:
      return phi4_;
    default:
      throw std::invalid_argument("FrankCloseFit::potential: mode must be 2, 3 or 4");
  }
}

void FrankCloseFit::precompute_logs() {
  const int m = n_ + l_;
  for (int copy = 0; copy < 2; ++copy) {
    log_val_[copy].setZero(m, m);
    log_dn_[copy].setZero(m, m);
    img_val_[copy].setZero(m, m);
    img_dn_[copy].setZero(m, m);
    reg_val_[copy].setZero(m, m);
    reg_dn_[copy].setZero(m, m);
    const double ym = copy == 0 ? 1.0 : -1.0;  // mirror to port
    for (int j = 0; j < m; ++j) {
      const double ay = ym * ya_(j), by = ym * yb_(j), az = za_(j), bz = zb_(j);
      for (int i = 0; i < m; ++i) {
        const bool hull_row = i < n_;
        const double py = hull_row ? mid_y_(i) : 0.5 * (ya_(i) + yb_(i));
        const double pz = hull_row ? mid_z_(i) : 0.0;
        const bool self = copy == 0 && i == j;
        // Lid rows take dphi/dz from below: the limit on a lid panel is taken on the side (0, -1).
        const double ny = hull_row ? nrm_y_(i) : 0.0, nz = hull_row ? nrm_z_(i) : -1.0;
        // ln r over the panel, ln r' over its image in z = 0 (a lid panel is its own image).
        const LogIntegral direct = log_segment(py, pz, ay, az, by, bz, self, ny, nz);
        const LogIntegral image = log_segment(py, pz, ay, -az, by, -bz, self && !hull_row, ny, nz);
        log_val_[copy](i, j) = direct.value;
        img_val_[copy](i, j) = image.value;
        if (hull_row) {
          log_dn_[copy](i, j) = direct.gy * ny + direct.gz * nz;
          img_dn_[copy](i, j) = image.gy * ny + image.gz * nz;
        } else {
          log_dn_[copy](i, j) = direct.gz;
          img_dn_[copy](i, j) = image.gz;
        }
      }
    }
  }
}

// The regular and wave parts of G, -2 S + 2 pi i exp(nu Z) cos(nu Y), integrated over each panel by
// Gauss-Legendre (more points when the field point is near the panel's image, where S has its
// w ln w behaviour), for the panel and its port mirror. Shared by both parities.
void FrankCloseFit::assemble_regular(double nu) {
  using C = std::complex<double>;
  const int m = n_ + l_;
  for (int copy = 0; copy < 2; ++copy) {
    const double ym = copy == 0 ? 1.0 : -1.0;
    for (int j = 0; j < m; ++j) {
      const double ay = ym * ya_(j), by = ym * yb_(j), az = za_(j), bz = zb_(j);
      const double plen = std::hypot(by - ay, bz - az);
      const double cy = 0.5 * (ay + by), cz = 0.5 * (az + bz);
      for (int i = 0; i < m; ++i) {
        const bool hull_row = i < n_;
        const double py = hull_row ? mid_y_(i) : 0.5 * (ya_(i) + yb_(i));
        const double pz = hull_row ? mid_z_(i) : 0.0;
        const double ny = hull_row ? nrm_y_(i) : 0.0, nz = hull_row ? nrm_z_(i) : 1.0;
        const bool near = std::hypot(py - cy, pz + cz) < 2.0 * plen;
        const Eigen::VectorXd& gx = near ? gauss_x_ : gauss_far_x_;
        const Eigen::VectorXd& gw = near ? gauss_w_ : gauss_far_w_;
        C value = 0.0, grad_y = 0.0, grad_z = 0.0;
        for (int q = 0; q < gx.size(); ++q) {
          const double qy = ay + gx(q) * (by - ay);
          const double qz = az + gx(q) * (bz - az);
          const double wq = gw(q) * plen;
          const double yy = py - qy, zz = pz + qz;
          const RegularWavePart s = regular_wave_part(yy, zz, nu);
          const double e = std::exp(nu * zz);
          const double c = std::cos(nu * yy), sn = std::sin(nu * yy);
          value += wq * C(-2.0 * s.s, 2.0 * kPi * e * c);
          grad_y += wq * C(-2.0 * s.s_y, -2.0 * kPi * nu * e * sn);
          grad_z += wq * C(-2.0 * s.s_z, 2.0 * kPi * nu * e * c);
        }
        reg_val_[copy](i, j) = value;
        reg_dn_[copy](i, j) = hull_row ? grad_y * ny + grad_z * nz : grad_z;
      }
    }
  }
}

// G = ln r + ln r' - 2 S + 2 pi i exp(nu Z) cos(nu Y) at finite frequency, ln r - ln r' at infinite
// frequency; hull rows carry dphi/dn = v_n, lid rows dphi/dz = 0 inside the section (see header).
void FrankCloseFit::assemble(bool infinite, int parity, int lid) {
  const int m = n_ + lid;
  const double sgn = static_cast<double>(parity);
  const double si = infinite ? -1.0 : 1.0;  // sign of the image term
  auto rows = [&](int r0, int nr) {
    system_.block(r0, 0, nr, m) =
        (log_dn_[0].block(r0, 0, nr, m) + si * img_dn_[0].block(r0, 0, nr, m) +
         sgn * (log_dn_[1].block(r0, 0, nr, m) + si * img_dn_[1].block(r0, 0, nr, m)))
            .cast<std::complex<double>>();
    if (!infinite)
      system_.block(r0, 0, nr, m) +=
          reg_dn_[0].block(r0, 0, nr, m) + sgn * reg_dn_[1].block(r0, 0, nr, m);
  };
  rows(0, n_);
  if (lid > 0) rows(n_, lid);
  potential_matrix_.leftCols(m) =
      (log_val_[0].topLeftCorner(n_, m) + si * img_val_[0].topLeftCorner(n_, m) +
       sgn * (log_val_[1].topLeftCorner(n_, m) + si * img_val_[1].topLeftCorner(n_, m)))
          .cast<std::complex<double>>();
  if (!infinite)
    potential_matrix_.leftCols(m) +=
        reg_val_[0].topLeftCorner(n_, m) + sgn * reg_val_[1].topLeftCorner(n_, m);
}

double FrankCloseFit::estimate_rcond(const Eigen::MatrixXcd&,
                                     const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu) {
  return lu.rcond();
}

SectionCoefficients2d FrankCloseFit::solve(double omega_rad_s, double rho_kg_m3, double g_m_s2) {
  if (!(omega_rad_s > 0.0) || !std::isfinite(omega_rad_s))
    throw core::InputError("frank: expected a positive finite frequency, got " +
                           std::to_string(omega_rad_s));
  const double nu = omega_rad_s * omega_rad_s / g_m_s2;  // deep-water wave number
  const int m = n_ + l_;
  SectionCoefficients2d c;
  assemble_regular(nu);
  for (int parity : {1, -1}) {
    assemble(false, parity, l_);
    lu_.compute(system_.topLeftCorner(m, m));
    (parity == 1 ? rcond_sym_ : rcond_anti_) = estimate_rcond(system_, lu_);
    rhs_.setZero();
    for (int i = 0; i < n_; ++i) {
      if (parity == 1) {
        rhs_(i, 0) = nrm_z_(i);
      } else {
        rhs_(i, 0) = nrm_y_(i);
        rhs_(i, 1) = mid_y_(i) * nrm_z_(i) - mid_z_(i) * nrm_y_(i);
      }
    }
    sigma_.topRows(m) = lu_.solve(rhs_.topRows(m));
    if (parity == 1) {
      phi3_.noalias() = potential_matrix_.leftCols(m) * sigma_.col(0).head(m);
    } else {
      phi2_.noalias() = potential_matrix_.leftCols(m) * sigma_.col(0).head(m);
      phi4_.noalias() = potential_matrix_.leftCols(m) * sigma_.col(1).head(m);
    }
  }
  // a_ij = -rho Re(int phi_j n_i dl), b_ij = rho w Im(int phi_j n_i dl), both sides of the contour
  // (Journee & Massie 2001, eq. 6.x; from p = -rho i w phi and F = -(i w a + b) v).
  const Eigen::ArrayXd n4 = mid_y_.array() * nrm_z_.array() - mid_z_.array() * nrm_y_.array();
  auto integral = [&](const Eigen::VectorXcd& phi, const Eigen::ArrayXd& ni) {
    return 2.0 * (phi.array() * (ni * len_.array()).cast<std::complex<double>>()).sum();
  };
  const std::complex<double> i33 = integral(phi3_, nrm_z_.array());
  const std::complex<double> i22 = integral(phi2_, nrm_y_.array());
  const std::complex<double> i44 = integral(phi4_, n4);
  const std::complex<double> i24 = 0.5 * (integral(phi4_, nrm_y_.array()) + integral(phi2_, n4));
  c.a33 = -rho_kg_m3 * i33.real();
  c.b33 = rho_kg_m3 * omega_rad_s * i33.imag();
  c.a22 = -rho_kg_m3 * i22.real();
  c.b22 = rho_kg_m3 * omega_rad_s * i22.imag();
  c.a44 = -rho_kg_m3 * i44.real();
  c.b44 = rho_kg_m3 * omega_rad_s * i44.imag();
  c.a24 = -rho_kg_m3 * i24.real();
  c.b24 = rho_kg_m3 * omega_rad_s * i24.imag();
  return c;
}

SectionCoefficients2d FrankCloseFit::solve_infinite_frequency(double rho_kg_m3) {
  SectionCoefficients2d c;
  for (int parity : {1, -1}) {
    assemble(true, parity, 0);
    lu_.compute(system_.topLeftCorner(n_, n_));
    rhs_.setZero();
    for (int i = 0; i < n_; ++i) {
      if (parity == 1) {
        rhs_(i, 0) = nrm_z_(i);
      } else {
        rhs_(i, 0) = nrm_y_(i);
        rhs_(i, 1) = mid_y_(i) * nrm_z_(i) - mid_z_(i) * nrm_y_(i);
      }
    }
    sigma_.topRows(n_) = lu_.solve(rhs_.topRows(n_));
    if (parity == 1) {
      phi3_.noalias() = potential_matrix_.leftCols(n_) * sigma_.col(0).head(n_);
    } else {
      phi2_.noalias() = potential_matrix_.leftCols(n_) * sigma_.col(0).head(n_);
      phi4_.noalias() = potential_matrix_.leftCols(n_) * sigma_.col(1).head(n_);
    }
  }
  const Eigen::ArrayXd n4 = mid_y_.array() * nrm_z_.array() - mid_z_.array() * nrm_y_.array();
  auto integral = [&](const Eigen::VectorXcd& phi, const Eigen::ArrayXd& ni) {
    return 2.0 * (phi.array().real() * ni * len_.array()).sum();
  };
  c.a33 = -rho_kg_m3 * integral(phi3_, nrm_z_.array());
  c.a22 = -rho_kg_m3 * integral(phi2_, nrm_y_.array());
  c.a44 = -rho_kg_m3 * integral(phi4_, n4);
  c.a24 = -rho_kg_m3 * 0.5 * (integral(phi4_, nrm_y_.array()) + integral(phi2_, n4));
  return c;
}

}  // namespace icesim::hydro
