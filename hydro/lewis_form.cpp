#include "hydro/lewis_form.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "hydro/green_function_2d.hpp"

namespace icesim::hydro {
namespace {
using C = std::complex<double>;
constexpr double kPi = std::numbers::pi;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One multipole: f(zeta) = sum_k coef_k zeta^(-power_k).
struct Multipole {
  std::vector<C> coef;
  std::vector<int> power;
};

}  // namespace

LewisCoefficients lewis_coefficients(double b, double t, double sigma) {
  if (!(b > 0.0))
    throw core::InputError("lewis.half_breadth_m: expected a positive number, got " + num(b));
  if (!(t > 0.0))
    throw core::InputError("lewis.draught_m: expected a positive number, got " + num(t));
  if (!(sigma > 0.0 && sigma < 1.5))
    throw core::InputError("lewis.area_coefficient: expected a number in (0, 1.5), got " +
                           num(sigma));
  const double h0 = b / t;
  // Journee & Massie 2001, section 6.3.2 (Lewis conformal mapping):
  //   C1 = (3 + 4 sigma/pi) + (1 - 4 sigma/pi) ((H0 - 1)/(H0 + 1))^2
  //   a3 = (-C1 + 3 + sqrt(9 - 2 C1)) / C1,  a1 = (1 + a3)(H0 - 1)/(H0 + 1),  M = b/(1 + a1 + a3)
  const double r = (h0 - 1.0) / (h0 + 1.0);
  const double c1 = (3.0 + 4.0 * sigma / kPi) + (1.0 - 4.0 * sigma / kPi) * r * r;
  const double disc = 9.0 - 2.0 * c1;
  if (disc < 0.0)
    throw core::InputError("lewis.area_coefficient: sigma = " + num(sigma) +
                           " with b/T = " + num(h0) + " has no Lewis form (9 - 2 C1 < 0)");
  LewisCoefficients c;
  c.a3 = (-c1 + 3.0 + std::sqrt(disc)) / c1;
  c.a1 = (1.0 + c.a3) * r;
  c.scale_m = b / (1.0 + c.a1 + c.a3);
  // One-to-one: the roots zeta^2 of zeta^4 - a1 zeta^2 - 3 a3 = 0 (zeros of dw/dzeta) inside |zeta|
  // < 1.
  const C d = std::sqrt(C(c.a1 * c.a1 + 12.0 * c.a3, 0.0));
  for (const C z2 : {0.5 * (c.a1 + d), 0.5 * (c.a1 - d)}) {
    if (std::abs(z2) >= 1.0)
      throw core::InputError(
          "lewis.area_coefficient: sigma = " + num(sigma) + " with b/T = " + num(h0) +
          " gives a Lewis contour with a loop (a1 = " + num(c.a1) + ", a3 = " + num(c.a3) +
          "); outside the Lewis validity range, use Frank close-fit");
  }
  // The half contour must stay on its side of the centreline.
  for (int i = 0; i <= 200; ++i) {
    const double th = -0.5 * kPi * i / 200.0;
    const C zeta = std::polar(1.0, th);
    const C w = c.scale_m * (zeta + c.a1 / zeta + c.a3 / (zeta * zeta * zeta));
    if (w.real() < -1e-9 * b || w.imag() > 1e-9 * b)
      throw core::InputError("lewis.area_coefficient: sigma = " + num(sigma) + " with b/T = " +
                             num(h0) + " gives a contour crossing the centreline or the waterline");
  }
  return c;
}

void lewis_contour(const LewisCoefficients& c, int points, std::vector<double>& y,
                   std::vector<double>& z) {
  y.resize(points);
  z.resize(points);
  for (int i = 0; i < points; ++i) {
    const double th = -0.5 * kPi + 0.5 * kPi * i / (points - 1);
    const C zeta = std::polar(1.0, th);
    const C w = c.scale_m * (zeta + c.a1 / zeta + c.a3 / (zeta * zeta * zeta));
    y[i] = std::max(w.real(), 0.0);
    z[i] = std::min(w.imag(), 0.0);
  }
  y.front() = 0.0;
  z.back() = 0.0;
}

void LewisParams::validate() const {
  if (multipoles < 1 || multipoles > 40)
    throw core::InputError("lewis.multipoles: expected an integer in [1, 40], got " +
                           std::to_string(multipoles));
  if (collocation < 2 * multipoles + 2)
    throw core::InputError("lewis.collocation: expected at least 2 * multipoles + 2 points, got " +
                           std::to_string(collocation));
}

LewisForm::LewisForm(double b, double t, double sigma, LewisParams p)
    : c_(lewis_coefficients(b, t, sigma)), p_(p) {
  p_.validate();
}

SectionCoefficients2d LewisForm::solve(double omega, double rho, double g) const {
  if (!(omega > 0.0))
    throw core::InputError("lewis: expected a positive frequency, got " + num(omega));
  const double nu = omega * omega / g;
  const double ms = c_.scale_m, a1 = c_.a1, a3 = c_.a3;
  const int nm = p_.multipoles, np = p_.collocation;
  const double vm = nu * ms;
  // Multipoles that satisfy phi_eta = nu |dw/dzeta| phi on the real zeta axis (derived from
  // Tasai 1959; Journee & Massie 2001, eq. 6.x):
  //   heave: zeta^-2m + i nu M [zeta^-(2m-1)/(2m-1) - a1 zeta^-(2m+1)/(2m+1) - 3 a3
  //   zeta^-(2m+3)/(2m+3)] sway:  zeta^-(2m+1) + i nu M [zeta^-2m/(2m) - a1 zeta^-(2m+2)/(2m+2) - 3
  //   a3 zeta^-(2m+4)/(2m+4)]
  auto make = [&](int lead, int first) {
    Multipole mp;
    mp.coef = {C(1.0, 0.0), C(0.0, vm / first), C(0.0, -vm * a1 / (first + 2)),
               C(0.0, -3.0 * vm * a3 / (first + 4))};
    mp.power = {lead, first, first + 2, first + 4};
    return mp;
  };
  SectionCoefficients2d out;
  for (int parity : {1, -1}) {
    std::vector<Multipole> poles;
    for (int m = 1; m <= nm; ++m)
      poles.push_back(parity == 1 ? make(2 * m, 2 * m - 1) : make(2 * m + 1, 2 * m));
    Eigen::MatrixXcd a(np, nm + 1);
    Eigen::VectorXcd rhs(np);
    Eigen::MatrixXcd phi(np, nm + 1);
    Eigen::VectorXd ny(np), nz(np), dl(np);
    for (int k = 0; k < np; ++k) {
      const double th = -0.5 * kPi + 0.5 * kPi * (k + 0.5) / np;
      const C zeta = std::polar(1.0, th);
      const C w = ms * (zeta + a1 / zeta + a3 / (zeta * zeta * zeta));
      const C dw = ms * (1.0 - a1 / (zeta * zeta) - 3.0 * a3 / (zeta * zeta * zeta * zeta));
      const C n = zeta * dw / std::abs(dw);  // unit normal into the fluid (conformal map)
      ny(k) = n.real();
      nz(k) = n.imag();
      dl(k) = std::abs(dw) * 0.5 * kPi / np;
      const double y = w.real(), z = std::min(w.imag(), -1e-12 * ms);
      const RegularWavePart s = regular_wave_part(y, z, nu);
      const double r2 = y * y + z * z;
      const double e = std::exp(nu * z), cy = std::cos(nu * y), sy = std::sin(nu * y);
      C val, gy, gz;
      if (parity == 1) {
        // Wave source at the origin on the free surface: G = 2 ln r - 2 S + 2 pi i e^{nu z} cos(nu
        // y).
        val = C(std::log(r2) - 2.0 * s.s, 2.0 * kPi * e * cy);
        gy = C(2.0 * y / r2 - 2.0 * s.s_y, -2.0 * kPi * nu * e * sy);
        gz = C(2.0 * z / r2 - 2.0 * s.s_z, 2.0 * kPi * nu * e * cy);
      } else {
        // Horizontal wave dipole: dG/dy0 = -dG/dy.
        val = -C(2.0 * y / r2 - 2.0 * s.s_y, -2.0 * kPi * nu * e * sy);
        gy = -C(2.0 * (z * z - y * y) / (r2 * r2) - 2.0 * s.s_yy, -2.0 * kPi * nu * nu * e * cy);
        gz = -C(-4.0 * y * z / (r2 * r2) - 2.0 * s.s_yz, -2.0 * kPi * nu * nu * e * sy);
      }
      a(k, 0) = gy * ny(k) + gz * nz(k);
      phi(k, 0) = val;
      for (int m = 0; m < nm; ++m) {
        C f = 0.0, fp = 0.0;
        for (std::size_t q = 0; q < poles[m].coef.size(); ++q) {
          const int pw = poles[m].power[q];
          f += poles[m].coef[q] * std::pow(zeta, -pw);
          fp += -static_cast<double>(pw) * poles[m].coef[q] * std::pow(zeta, -pw - 1);
        }
        // d(phi)/dn = Re[(df/dw) n] with df/dw = f'(zeta)/w'(zeta) = phi_y - i phi_z.
        a(k, m + 1) = (fp / dw * n).real();
        phi(k, m + 1) = f.real();
      }
      rhs(k) = parity == 1 ? nz(k) : ny(k);
    }
    const Eigen::VectorXcd coef = a.colPivHouseholderQr().solve(rhs);
    const Eigen::VectorXcd pot = phi * coef;
    const Eigen::VectorXd& ni = parity == 1 ? nz : ny;
    C integral = 0.0;
    for (int k = 0; k < np; ++k) integral += 2.0 * pot(k) * ni(k) * dl(k);
    // a = -rho Re(int phi n dl), b = rho w Im(int phi n dl) (same convention as FrankCloseFit).
    if (parity == 1) {
      out.a33 = -rho * integral.real();
      out.b33 = rho * omega * integral.imag();
    } else {
      out.a22 = -rho * integral.real();
      out.b22 = rho * omega * integral.imag();
    }
  }
  return out;
}

}  // namespace icesim::hydro
