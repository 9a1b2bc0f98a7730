#include "hydro/fftw_support.hpp"

namespace icesim::hydro {

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace icesim::hydro
