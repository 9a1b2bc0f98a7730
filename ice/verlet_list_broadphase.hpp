#pragma once
// A Verlet neighbour list (Verlet 1967, Phys. Rev. 159:98; the "skin" of Allen & Tildesley,
// "Computer Simulation of Liquids", 2nd ed. 2017, sec. 5.3.1) over the uniform grid: the grid
// runs with every radius enlarged by half a skin s, and its pair list is reused while no sphere
// has moved more than s/2 from where it was when the list was built. Two spheres that overlap
// now were then at most r_i + r_j + s apart, so they are in the list: filtering the list with the
// exact overlap test gives exactly the grid's pairs, in the same (i, j) order, bit for bit. A
// packed field moves millimetres per step, so the grid is rebuilt every few hundred steps
// instead of every step; a fast field rebuilds more often, never less exactly.
#include <cstdint>
#include <vector>

#include "ice/broadphase.hpp"

namespace icesim::ice {

class VerletListBroadphase {
 public:
  // The skin as a share of the largest radius of the set at a rebuild.
  explicit VerletListBroadphase(double skin_share_of_largest_radius = 0.05);
  void find_pairs(const SphereSet& s, std::vector<CandidatePair>& out);
  // The spheres' slots changed meaning (another active set): the next call rebuilds.
  void invalidate() { valid_ = false; }
  std::uint64_t rebuilds() const { return rebuilds_; }
  std::uint64_t calls() const { return calls_; }

 private:
  bool list_still_covers(const SphereSet& s) const;
  void rebuild(const SphereSet& s);
  double skin_share_;
  UniformGridBroadphase grid_;
  std::vector<CandidatePair> list_;             // pairs of the enlarged spheres, (i, j) order
  std::vector<double> x0_, y0_, z0_, r0_, rs_;  // centres and radii at the build, enlarged radii
  double half_skin_m_ = 0.0;
  bool valid_ = false;
  std::uint64_t rebuilds_ = 0, calls_ = 0;
};

}  // namespace icesim::ice
