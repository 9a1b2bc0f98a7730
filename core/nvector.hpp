#pragma once
// The N_Vector icesim hands to SUNDIALS, behind two functions so the implementation can change
// without touching the integrator adapter.
#include <sundials/sundials_nvector.h>

namespace icesim::core {

N_Vector make_nvector(sunindextype length, SUNContext ctx);
double* nvector_data(N_Vector v);

}  // namespace icesim::core
