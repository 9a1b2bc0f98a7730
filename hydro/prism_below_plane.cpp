#include "hydro/prism_below_plane.hpp"

#include <cmath>

namespace icesim::hydro {

namespace {

// Raw moments up to degree 2 of a polygon: integrals of 1, x, y, x^2, xy, y^2 (Steger 1996).
struct Moments {
  double a = 0.0, sx = 0.0, sy = 0.0, xx = 0.0, xy = 0.0, yy = 0.0;
};

Moments moments(const double* x, const double* y, std::size_t n) {
  Moments m;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const double c = x[i] * y[j] - x[j] * y[i];
    m.a += c;
    m.sx += (x[i] + x[j]) * c;
    m.sy += (y[i] + y[j]) * c;
    m.xx += (x[i] * x[i] + x[i] * x[j] + x[j] * x[j]) * c;
    m.yy += (y[i] * y[i] + y[i] * y[j] + y[j] * y[j]) * c;
    m.xy += (x[i] * y[j] + 2.0 * x[i] * y[i] + 2.0 * x[j] * y[j] + x[j] * y[i]) * c;
  }
  m.a /= 2.0;
  m.sx /= 6.0;
  m.sy /= 6.0;
  m.xx /= 12.0;
  m.yy /= 12.0;
  m.xy /= 24.0;
  return m;
}

// Keeps the part of the convex polygon (x, y) where c0 + cx x + cy y > 0 (Sutherland-Hodgman
// with one edge); returns the vertex count written to (rx, ry).
std::size_t clip(std::span<const double> x, std::span<const double> y, double c0, double cx,
                 double cy, double* rx, double* ry) {
  const std::size_t n = x.size();
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const double fi = c0 + cx * x[i] + cy * y[i], fj = c0 + cx * x[j] + cy * y[j];
    if (fi > 0.0) {
      rx[m] = x[i];
      ry[m] = y[i];
      ++m;
    }
    if ((fi > 0.0) != (fj > 0.0)) {
      const double u = fi / (fi - fj);
      rx[m] = x[i] + u * (x[j] - x[i]);
      ry[m] = y[i] + u * (y[j] - y[i]);
      ++m;
    }
  }
  return m;
}

// Integrals of h, x h, y h, h^2 over a polygon with moments m, h = al + be x + ga y.
struct Linear {
  double h, xh, yh, hh;
};
Linear linear(const Moments& m, double al, double be, double ga) {
  return {al * m.a + be * m.sx + ga * m.sy, al * m.sx + be * m.xx + ga * m.xy,
          al * m.sy + be * m.xy + ga * m.yy,
          al * al * m.a + 2.0 * al * be * m.sx + 2.0 * al * ga * m.sy + be * be * m.xx +
              2.0 * be * ga * m.xy + ga * ga * m.yy};
}

}  // namespace

PrismBelowPlane prism_below_plane(std::span<const double> ox, std::span<const double> oy,
                                  double half_thickness_m, double s0_m, const core::Vec3& g,
                                  std::span<double> scratch_x, std::span<double> scratch_y) {
  const double ht = half_thickness_m, t = 2.0 * ht;
  // Mirror an upside-down prism (g_z > 0) in z; keep the plane off the vertical.
  const bool flip = g.z() > 0.0;
  double gz = flip ? -g.z() : g.z();
  if (gz > -1e-9) gz = -1e-9;
  // Wet height of the column at (x, y): h = zeta + t/2, zeta = (s0 + g_x x + g_y y) / (-g_z).
  const double al = s0_m / -gz + ht, be = g.x() / -gz, ga = g.y() / -gz;
  const std::size_t n = ox.size();
  double* ax = scratch_x.data();
  double* ay = scratch_y.data();
  double* bx = scratch_x.data() + n + 2;
  double* by = scratch_y.data() + n + 2;
  // Region A: h > 0 (some water in the column); region B inside it: h > t (column full).
  const std::size_t na = clip(ox, oy, al, be, ga, ax, ay);
  PrismBelowPlane out;
  if (na < 3) return out;
  const std::size_t nb = clip(std::span<const double>(ax, na), std::span<const double>(ay, na),
                              al - t, be, ga, bx, by);
  const Linear la = linear(moments(ax, ay, na), al, be, ga);
  Linear lb{0.0, 0.0, 0.0, 0.0};
  Moments mb;
  if (nb >= 3) {
    mb = moments(bx, by, nb);
    lb = linear(mb, al, be, ga);
  }
  // On A the column holds h; on B the clamp replaces h by t: subtract (h - t) there.
  //   V = int_A h - int_B (h - t),  int x dV likewise,
  //   int z dV = int_A (h^2/2 - h t/2) - int_B (h^2/2 - h t/2)   (a full column has int z = 0).
  const double v = la.h - (lb.h - t * mb.a);
  if (!(v > 0.0)) return out;
  const double vx = la.xh - (lb.xh - t * mb.sx);
  const double vy = la.yh - (lb.yh - t * mb.sy);
  const double vz = (0.5 * la.hh - ht * la.h) - (0.5 * lb.hh - ht * lb.h);
  out.volume_m3 = v;
  out.centroid_m = core::Vec3(vx / v, vy / v, (flip ? -vz : vz) / v);
  return out;
}

}  // namespace icesim::hydro
