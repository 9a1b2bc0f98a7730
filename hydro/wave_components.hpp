#pragma once
// A set of linear wave components, structure-of-arrays: component i is
//   eta_i = a_i cos(k_i (x cos theta_i + y sin theta_i) - omega_i t + phi_i).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace icesim::hydro {

struct WaveComponents {
  std::vector<double> amplitude_m;
  std::vector<double> omega_rad_s;
  std::vector<double> k_rad_m;
  std::vector<double> direction_rad;  // travel direction, from +x counter-clockwise
  std::vector<double> phase_rad;
  // When the frequencies lie on a lattice omega_i = lattice_index[i] * frequency_step_rad_s (as
  // make_realisation produces), FFT synthesis can use it. Empty / 0 for explicit lists.
  double frequency_step_rad_s = 0.0;
  std::vector<std::int64_t> lattice_index;

  std::size_t size() const { return amplitude_m.size(); }
  // Equal lengths, finite values, a >= 0, omega > 0, k > 0; throws core::InputError.
  void validate() const;
};

}  // namespace icesim::hydro
