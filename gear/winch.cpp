#include "gear/winch.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace icesim::gear {

void WinchParams::validate(const std::string& key) const {
  if (!(remove_fraction > 0.0 && remove_fraction < 1.0))
    throw core::InputError(key + ".remove_fraction: expected a number in (0, 1), got " +
                           std::to_string(remove_fraction));
  if (!(insert_fraction >= 1.0 + remove_fraction))
    throw core::InputError(key +
                           ".insert_fraction: expected a number >= 1 + remove_fraction, got " +
                           std::to_string(insert_fraction));
  if (minimum_segments < 1)
    throw core::InputError(key + ".minimum_segments: expected an integer >= 1, got " +
                           std::to_string(minimum_segments));
}

double merged_unstretched_length(double chord_m, double lower_stretched_m,
                                 double lower_unstretched_m) {
  // Strain of the lower segment; a slack one (e < 0) stays slack with the same ratio.
  const double ratio = lower_stretched_m / lower_unstretched_m;  // 1 + e1
  return chord_m / std::max(ratio, 1e-6);
}

}  // namespace icesim::gear
