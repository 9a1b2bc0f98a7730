#include "core/nvector.hpp"

#include <nvector/nvector_serial.h>

namespace icesim::core {

N_Vector make_nvector(sunindextype length, SUNContext ctx) { return N_VNew_Serial(length, ctx); }
double* nvector_data(N_Vector v) { return N_VGetArrayPointer(v); }

}  // namespace icesim::core
