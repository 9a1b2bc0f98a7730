#include "ice/verlet_list_broadphase.hpp"

#include <algorithm>

namespace icesim::ice {

VerletListBroadphase::VerletListBroadphase(double skin_share_of_largest_radius)
    : skin_share_(skin_share_of_largest_radius) {}

bool VerletListBroadphase::list_still_covers(const SphereSet& s) const {
  const std::size_t n = s.size();
  if (!valid_ || n != x0_.size()) return false;
  // Rebuild a little before s/2: the inclusion argument must survive the rounding of the
  // distance tests (relative 1e-15), and a radius that changed invalidates the list.
  const double limit = 0.999 * half_skin_m_;
  const double limit2 = limit * limit;
  bool covered = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = s.x[i] - x0_[i], dy = s.y[i] - y0_[i], dz = s.z[i] - z0_[i];
    covered &= dx * dx + dy * dy + dz * dz <= limit2 && s.radius_m[i] == r0_[i];
  }
  return covered;
}

void VerletListBroadphase::rebuild(const SphereSet& s) {
  const std::size_t n = s.size();
  x0_.assign(s.x.begin(), s.x.end());
  y0_.assign(s.y.begin(), s.y.end());
  z0_.assign(s.z.begin(), s.z.end());
  r0_.assign(s.radius_m.begin(), s.radius_m.end());
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) r_max = std::max(r_max, s.radius_m[i]);
  half_skin_m_ = 0.5 * skin_share_ * r_max;
  rs_.resize(n);
  for (std::size_t i = 0; i < n; ++i) rs_[i] = s.radius_m[i] + half_skin_m_;
  grid_.find_pairs(SphereSet{s.x, s.y, s.z, rs_}, list_);
  valid_ = true;
  ++rebuilds_;
}

void VerletListBroadphase::find_pairs(const SphereSet& s, std::vector<CandidatePair>& out) {
  ++calls_;
  if (!list_still_covers(s)) rebuild(s);
  out.clear();
  // The grid's own overlap test, the same arithmetic in the same order (i first).
  for (const CandidatePair& p : list_) {
    const double dx = s.x[p.i] - s.x[p.j], dy = s.y[p.i] - s.y[p.j], dz = s.z[p.i] - s.z[p.j];
    const double r = s.radius_m[p.i] + s.radius_m[p.j];
    if (dx * dx + dy * dy + dz * dz <= r * r) out.push_back(p);
  }
}

}  // namespace icesim::ice
