#pragma once
// A fixed, deterministic cable configuration for the EI = 0 regression test (test_cable_bending):
// two sections, a point mass, current, seabed, internal and settling damping, and a perturbed
// random state; its derivatives were recorded from main before bending was added.
#include <memory>
#include <random>
#include <vector>

#include "core/system.hpp"
#include "gear/cable_block.hpp"
#include "tests/gear/uniform_current_water.hpp"

namespace icesim::gear::testing {

// ei: the sections' bending stiffness (0 for the recorded values).
inline CableParams golden_params(double ei = 0.0) {
  CableSection rope;
  rope.segments = 4;
  rope.segment_length_m = 1.5;
  rope.mass_per_length_kg_m = 0.3;
  rope.diameter_m = 0.016;
  rope.axial_stiffness_n = 2.0e5;
  rope.internal_damping_n_s = 50.0;
  rope.bending_stiffness_n_m2 = ei;
  CableSection pot = rope;
  pot.segments = 2;
  pot.segment_length_m = 0.6;
  pot.mass_per_length_kg_m = 15.0;
  pot.diameter_m = 0.3;
  pot.axial_stiffness_n = 1.0e6;
  CableParams p;
  p.sections = {rope, pot};
  p.point_masses = {PointMass{3, 5.0, 0.004, 0.1, 1.1, 0.8}};
  p.top_position_m = {0, 0, 1.0};
  p.bottom_position_m = {2.0, 0, -6.0};
  p.settling_damping_1_s = 0.1;
  return p;
}

// The block's state, perturbed by U(-0.2, 0.2) m and U(-0.5, 0.5) m/s from the initial line.
inline std::vector<double> golden_state(const core::System& sys) {
  std::vector<double> x(sys.state_size());
  sys.initial_state(x);
  std::mt19937_64 g(20261214);
  auto unit = [&g] { return static_cast<double>(g() >> 11) * 0x1.0p-53; };
  const std::size_t n = (x.size() - 2) / CableBlock::kStride;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      x[CableBlock::position_index(i, k)] += 0.4 * (unit() - 0.5);
      x[CableBlock::velocity_index(i, k)] += 1.0 * (unit() - 0.5);
    }
  return x;
}

inline std::unique_ptr<core::System> golden_system(const CableParams& p) {
  auto sys = std::make_unique<core::System>();
  auto water = std::make_shared<UniformCurrentWater>(core::Vec3(0.3, 0.1, 0.0), 6.5);
  sys->add(std::make_unique<CableBlock>("golden", p, water));
  sys->finalize();
  return sys;
}

}  // namespace icesim::gear::testing
