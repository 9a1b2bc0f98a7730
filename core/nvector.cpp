#include "core/nvector.hpp"

#include "core/fast_nvector.hpp"

namespace icesim::core {

// The project's own vector (core/fast_nvector.hpp), bit-identical to N_Vector_Serial and several
// times faster than the Debian library's unoptimised build. It reports the serial vector's ID,
// because SUNDIALS' dense linear solver (CVODE BDF) accepts only that ID.
N_Vector make_nvector(sunindextype length, SUNContext ctx) {
  FastNVectorOptions options;
  options.id = FastNVectorId::kSerial;
  return make_fast_nvector(length, ctx, options);
}
double* nvector_data(N_Vector v) { return fast_nvector_data(v); }

}  // namespace icesim::core
