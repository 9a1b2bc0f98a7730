#pragma once
// Composite Gauss-Legendre quadrature: the workhorse for spectral moments and band integrals.
// Twenty nodes per panel integrate polynomials of degree 39 exactly, so smooth spectra converge
// to rounding with a few hundred panels.
#include <array>
#include <cstddef>

namespace icesim::hydro {

struct GaussLegendre20 {
  std::array<double, 20> node{};    // on [-1, 1]
  std::array<double, 20> weight{};  // sums to 2
};

// The 20-point rule, computed once by Newton iteration on P_20 (Abramowitz & Stegun 25.4.29).
const GaussLegendre20& gauss_legendre_20();

// Integral of f over [a, b] split into `panels` equal panels.
template <class F>
double integrate_gl(F&& f, double a, double b, std::size_t panels) {
  const GaussLegendre20& r = gauss_legendre_20();
  const double h = (b - a) / static_cast<double>(panels);
  double sum = 0.0;
  for (std::size_t p = 0; p < panels; ++p) {
    const double mid = a + (static_cast<double>(p) + 0.5) * h;
    double s = 0.0;
    for (std::size_t j = 0; j < r.node.size(); ++j) s += r.weight[j] * f(mid + 0.5 * h * r.node[j]);
    sum += 0.5 * h * s;
  }
  return sum;
}

}  // namespace icesim::hydro
