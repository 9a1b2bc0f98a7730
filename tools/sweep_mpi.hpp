#pragma once
// `mpirun -n K icesim sweep FILE --mpi`: rank 0 hands out cases one at a time to whichever rank
// asks for work; the other ranks run each case as a child process like the local path
// (tools/sweep_case.hpp) and send its record back. Rank 0 only schedules (with one rank it runs
// the cases itself) and writes the summary. MPI_Init is called only here.
#include <functional>
#include <string>

#include "tools/sweep_case.hpp"
#include "tools/sweep_spec.hpp"

namespace icesim::tools {

bool mpi_available();
// `plan` runs on rank 0 only (its InputError is printed there and every rank returns 2). Returns
// this rank's exit status: 0 all cases ok, 1 a case failed, 2 bad input. Without MPI: throws
// core::InputError.
int run_sweep_mpi(const SweepSpec& spec, const std::string& out_dir,
                  const std::function<SweepPlan()>& plan);

}  // namespace icesim::tools
