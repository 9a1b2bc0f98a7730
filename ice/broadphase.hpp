#pragma once
// Broadphase: candidate pairs (i < j) of bodies whose bounding spheres overlap, from
// structure-of-arrays centres and radii. Output is sorted by (i, j), without duplicates, so both
// methods give the same list in the same order on every machine. Workspaces are members and are
// reused between calls: after the first calls nothing allocates unless N or the pair count grows.
#include <cstdint>
#include <span>
#include <vector>

namespace icesim::ice {

struct CandidatePair {
  std::uint32_t i;
  std::uint32_t j;
  friend bool operator==(const CandidatePair&, const CandidatePair&) = default;
};

struct SphereSet {
  std::span<const double> x, y, z, radius_m;
  std::size_t size() const { return x.size(); }
};

// O(N) uniform grid over (x, y) (floes float on the surface; z is tested exactly but not
// gridded). Cell size is twice the largest radius, so overlapping spheres lie in adjacent cells;
// if the field is sparse the cell is enlarged to keep the cell count near 2 N.
class UniformGridBroadphase {
 public:
  void find_pairs(const SphereSet& s, std::vector<CandidatePair>& out);

 private:
  std::vector<std::uint32_t> cell_of_, cell_start_, items_, scratch_;
  std::vector<double> cx_, cy_, cz_, cr_;  // sphere centres and radii in cell order
};

// Sort-and-sweep on x intervals with the previous order kept (insertion sort after the first call:
// near O(N) when bodies move little), then y and z tests.
class SweepAndPruneBroadphase {
 public:
  void find_pairs(const SphereSet& s, std::vector<CandidatePair>& out);

 private:
  std::vector<std::uint32_t> order_;
  std::vector<double> lo_;
  std::vector<std::uint64_t> keys_;
};

// Reference O(N^2) search (tests).
void brute_force_pairs(const SphereSet& s, std::vector<CandidatePair>& out);

using DefaultBroadphase = UniformGridBroadphase;

}  // namespace icesim::ice
