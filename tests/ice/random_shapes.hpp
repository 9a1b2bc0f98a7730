#pragma once
// Seeded random convex prisms and poses for the contact tests and benchmark. Doubles come from the
// raw 64-bit output of std::mt19937_64 (top 53 bits), identical on every machine.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/convex_polyhedron.hpp"

namespace icesim::testing {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
  core::Vec3 unit_vector() {
    for (;;) {
      const core::Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double n = v.norm();
      if (n > 0.1 && n < 1.0) return v / n;
    }
  }
  core::Quat rotation() {
    for (;;) {
      const Eigen::Vector4d q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double n = q.norm();
      if (n > 0.1 && n < 1.0) return core::Quat(q(0) / n, q(1) / n, q(2) / n, q(3) / n);
    }
  }

 private:
  std::mt19937_64 g_;
};

// A convex polygon with `sides` vertices on an ellipse (semi-axes a, b), counter-clockwise.
inline std::vector<Eigen::Vector2d> random_polygon(Rng& rng, int sides, double a, double b) {
  std::vector<double> t(sides);
  // Jittered angles keep neighbouring vertices apart (no near-degenerate edges).
  const double step = 2.0 * std::numbers::pi / sides;
  const double phase = rng.uniform(0, step);
  for (int i = 0; i < sides; ++i) t[i] = phase + step * (i + rng.uniform(-0.3, 0.3));
  std::vector<Eigen::Vector2d> p;
  for (double ti : t) p.emplace_back(a * std::cos(ti), b * std::sin(ti));
  return p;
}

inline core::ConvexPolyhedron random_prism(Rng& rng) {
  const int sides = rng.integer(3, 10);
  const double a = rng.uniform(0.5, 2.0), b = rng.uniform(0.5, 2.0);
  const double h = rng.uniform(0.2, 1.0);
  return core::ConvexPolyhedron::from_prism(random_polygon(rng, sides, a, b), -0.9 * h, 0.1 * h);
}

}  // namespace icesim::testing
