#include "hydro/gauss_legendre.hpp"

#include <cmath>
#include <numbers>

namespace icesim::hydro {

namespace {

GaussLegendre20 make_rule() {
  GaussLegendre20 r;
  constexpr int n = 20;
  for (int i = 0; i < n; ++i) {
    // Initial guess for the i-th root (A&S 22.16.6 asymptotic form), refined by Newton on the
    // three-term recurrence for P_n (A&S 22.7.10).
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);  // P_n'(x), A&S 22.8.5
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    r.node[static_cast<std::size_t>(i)] = x;
    r.weight[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);  // A&S 25.4.29
  }
  return r;
}

}  // namespace

const GaussLegendre20& gauss_legendre_20() {
  static const GaussLegendre20 rule = make_rule();
  return rule;
}

}  // namespace icesim::hydro
