#include "hydro/section_hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.hpp"

namespace icesim::hydro {

SubmergedSection submerged_section(const Station& st, double wl) {
  SubmergedSection s;
  if (st.z_m.back() < wl - 1e-9) {
    char buf[160];
    std::snprintf(
        buf, sizeof buf,
        "body plan: station x = %.6g m: offsets end at z = %.6g m, below the waterline at "
        "%.6g m above the keel",
        st.x_m, st.z_m.back(), wl);
    throw core::InputError(buf);
  }
  if (st.z_m.front() >= wl) return s;  // dry keel: nothing submerged
  for (std::size_t i = 0; i < st.z_m.size() && st.z_m[i] < wl; ++i) {
    s.y_m.push_back(st.y_m[i]);
    s.z_m.push_back(st.z_m[i] - wl);
  }
  s.y_m.push_back(st.half_breadth_at(wl));
  s.z_m.push_back(0.0);
  s.waterline_half_breadth_m = s.y_m.back();
  // Polygon of the full section (both sides): A = 2 int y dz, first moment int z dA = 2 int y z dz,
  // exact for piecewise-linear y(z).
  double area = 0.0, moment = 0.0;
  for (std::size_t i = 1; i < s.z_m.size(); ++i) {
    const double z0 = s.z_m[i - 1], z1 = s.z_m[i], y0 = s.y_m[i - 1], y1 = s.y_m[i];
    const double h = z1 - z0;
    area += h * (y0 + y1);                                                // 2 * trapezoid
    moment += 2.0 * h * (y0 * (2 * z0 + z1) + y1 * (z0 + 2 * z1)) / 6.0;  // 2 int y z dz
  }
  s.area_m2 = area;
  s.centroid_z_m = area > 0.0 ? moment / area : 0.0;
  return s;
}

HullHydrostatics hull_hydrostatics(const BodyPlan& plan, const LoadingCondition& load) {
  plan.validate();
  load.validate();
  const double lpp = plan.length_m();
  const std::size_t n = plan.stations.size();
  std::vector<double> x(n), a(n), az(n), b(n), wl(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Station& st = plan.stations[i];
    x[i] = st.x_m;
    wl[i] = load.draught_at(st.x_m, lpp);
    const SubmergedSection s = submerged_section(st, wl[i]);
    a[i] = s.area_m2;
    az[i] = s.area_m2 * (s.centroid_z_m + wl[i]);  // about the keel
    b[i] = s.waterline_half_breadth_m;
  }
  auto trap = [&](auto f) {
    double sum = 0.0;
    for (std::size_t i = 1; i < n; ++i) sum += 0.5 * (x[i] - x[i - 1]) * (f(i - 1) + f(i));
    return sum;
  };
  HullHydrostatics h;
  h.volume_m3 = trap([&](std::size_t i) { return a[i]; });
  if (!(h.volume_m3 > 0.0))
    throw core::InputError("loading.draught_m: the hull has no displacement at this draught");
  h.lcb_m = trap([&](std::size_t i) { return a[i] * x[i]; }) / h.volume_m3;
  h.kb_m = trap([&](std::size_t i) { return az[i]; }) / h.volume_m3;
  h.waterplane_area_m2 = trap([&](std::size_t i) { return 2.0 * b[i]; });
  h.lcf_m = trap([&](std::size_t i) { return 2.0 * b[i] * x[i]; }) / h.waterplane_area_m2;
  h.waterplane_it_m4 = trap([&](std::size_t i) { return 2.0 / 3.0 * b[i] * b[i] * b[i]; });
  h.waterplane_il_lcf_m4 =
      trap([&](std::size_t i) { return 2.0 * b[i] * (x[i] - h.lcf_m) * (x[i] - h.lcf_m); });
  h.bmt_m = h.waterplane_it_m4 / h.volume_m3;
  h.bml_m = h.waterplane_il_lcf_m4 / h.volume_m3;
  h.max_half_breadth_m = *std::max_element(b.begin(), b.end());
  return h;
}

}  // namespace icesim::hydro
