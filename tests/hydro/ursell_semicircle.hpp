#pragma once
// Reference solution for a heaving semicircle (radius R) on deep water: Ursell's (1949) multipole
// method in its original stream-function form, written for the tests independently of the library's
// Green-function code (hydro/green_function_2d) and multipole code (hydro/lewis_form):
//
//   Omega(w) = c0 [ -2 P(w) + 2 pi i e^{-i nu w} ] + sum_m c_m [ (R/w)^{2m} + i nu R/(2m-1)
//   (R/w)^{2m-1} ]
//
// with w = y + i z (z up), P(w) = PV int_0^inf e^{-ikw}/(k - nu) dk the free-surface wave source at
// the origin (Wehausen & Laitone 1960, eq. 13.31), and the multipoles of Ursell (1949, eq. 11) that
// satisfy nu phi = phi_z on z = 0. The body condition for unit heave velocity is the Dirichlet
// condition psi = Im Omega = -y on the contour (Ursell 1949, section 3). P is evaluated by direct
// quadrature: on the real k axis with the pole subtracted where the point is deep (|y| < |z|),
// otherwise along the steepest-descent ray k = t exp(i beta), beta = -arg(w) - pi/2, plus the
// residue
// -+ i pi e^{-i nu w} crossed on the way (Cauchy's theorem).
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace icesim::test {

inline void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double d = p1 / dp;
      t -= d;
      if (std::abs(d) < 1e-15) break;
    }
    x[i] = t;  // on [-1, 1]
    w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
  }
}

// Composite Gauss-Legendre of f over [a, b] in `panels` pieces.
template <class F>
std::complex<double> integrate(F f, double a, double b, int panels) {
  static std::vector<double> gx, gw;
  if (gx.empty()) gauss_legendre(10, gx, gw);
  std::complex<double> s = 0.0;
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    for (std::size_t i = 0; i < gx.size(); ++i) s += 0.5 * h * gw[i] * f(c + 0.5 * h * gx[i]);
  }
  return s;
}

// P(w) = PV int_0^inf exp(-i k w) / (k - nu) dk for Im w < 0.
inline std::complex<double> wave_source_pv(std::complex<double> w, double nu) {
  using C = std::complex<double>;
  const C i(0.0, 1.0);
  const double y = w.real(), z = w.imag();
  if (std::abs(y) < std::abs(z)) {
    const C pole = std::exp(-i * nu * w);
    const C near = integrate([&](double k) { return (std::exp(-i * k * w) - pole) / (k - nu); },
                             0.0, 2.0 * nu, 8);
    const double tmax = 45.0 / std::abs(z);
    const C tail = integrate([&](double t) { return std::exp(-i * (2.0 * nu + t) * w) / (nu + t); },
                             0.0, tmax, 60);
    return near + tail;
  }
  const double beta = -std::arg(w) - 0.5 * std::numbers::pi;
  const C e = std::polar(1.0, beta);
  const double a = std::abs(w);
  const C ray =
      integrate([&](double t) { return std::exp(-t * a) * e / (t * e - nu); }, 0.0, 45.0 / a, 60);
  return ray - (y > 0 ? 1.0 : -1.0) * i * std::numbers::pi * std::exp(-i * nu * w);
}

struct SemicircleHeave {
  double added_mass_coefficient;  // a33 / (rho pi R^2 / 2)
  double damping_coefficient;     // b33 / (rho pi R^2 / 2 * omega)
};

// Heave of a semicircle of radius r at nu = omega^2 / g (per unit length, normalised).
inline SemicircleHeave ursell_semicircle_heave(double r, double nu, int multipoles = 10,
                                               int points = 90) {
  using C = std::complex<double>;
  const C i(0.0, 1.0);
  Eigen::MatrixXcd a(points, multipoles + 1), phi(points, multipoles + 1);
  Eigen::VectorXcd rhs(points);
  std::vector<double> nz(points);
  for (int k = 0; k < points; ++k) {
    const double th = 0.5 * std::numbers::pi * (k + 0.5) / points;  // from the keel
    const C w(r * std::sin(th), -r * std::cos(th));
    nz[k] = -std::cos(th);
    // Wave source: its real and imaginary (radiating) parts are separate real harmonic functions.
    const C p = wave_source_pv(w, nu);
    const C src_re = -2.0 * p;                                        // -2 F + i(-2 Im P)
    const C src_im = 2.0 * std::numbers::pi * std::exp(-i * nu * w);  // 2 pi (cos, -sin) e^{nu z}
    // Omega = c0 (src_re + i src_im): potential Re-parts, stream function Im-parts.
    phi(k, 0) = src_re.real() + i * src_im.real();
    a(k, 0) = src_re.imag() + i * src_im.imag();
    for (int m = 1; m <= multipoles; ++m) {
      const C f =
          std::pow(r / w, 2 * m) + i * (nu * r / (2.0 * m - 1.0)) * std::pow(r / w, 2 * m - 1);
      phi(k, m) = f.real();
      a(k, m) = f.imag();
    }
    rhs(k) = -w.real();  // psi = -y for unit heave velocity
  }
  const Eigen::VectorXcd c = a.colPivHouseholderQr().solve(rhs);
  const Eigen::VectorXcd pot = phi * c;
  C integral = 0.0;
  const double dl = r * 0.5 * std::numbers::pi / points;
  for (int k = 0; k < points; ++k) integral += 2.0 * pot(k) * nz[k] * dl;
  // a33 = -rho Re(int phi n3 dl), b33 = rho omega Im(int phi n3 dl) for exp(+i omega t).
  const double m0 = 0.5 * std::numbers::pi * r * r;
  return {-integral.real() / m0, integral.imag() / m0};
}

}  // namespace icesim::test
