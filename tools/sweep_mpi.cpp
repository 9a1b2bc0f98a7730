#include "tools/sweep_mpi.hpp"

#include <cstdio>
#include <deque>

#include "core/errors.hpp"
#include "tools/sweep_stop.hpp"
#include "tools/sweep_summary.hpp"

#ifdef ICESIM_WITH_MPI
#include <mpi.h>
#endif

namespace icesim::tools {

#ifndef ICESIM_WITH_MPI

bool mpi_available() { return false; }

int run_sweep_mpi(const SweepSpec&, const std::string&, const std::function<SweepPlan()>&) {
  throw core::InputError(
      "--mpi: this icesim was built without MPI (configure with OpenMPI installed, or use --jobs "
      "N or --emit-slurm)");
}

#else

bool mpi_available() { return true; }

namespace {

constexpr int kTagReady = 1;  // worker -> 0: a finished case's record ("" for the first request)
constexpr int kTagWork = 2;   // 0 -> worker: a case index
constexpr int kTagStop = 3;   // 0 -> worker: no more cases

std::string receive_text(int* source) {
  MPI_Status st;
  MPI_Probe(MPI_ANY_SOURCE, kTagReady, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagReady, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  *source = st.MPI_SOURCE;
  return text;
}

int schedule(const SweepSpec& spec, const std::string& out_dir, SweepPlan plan, int ranks) {
  write_summary(spec, plan.outcomes, out_dir);
  std::deque<std::size_t> queue(plan.to_run.begin(), plan.to_run.end());
  std::size_t done = 0, failed = 0;
  auto record = [&](const std::string& text) {
    const JsonValue r = parse_json(text);
    const auto index = static_cast<std::size_t>(r.find("case_index")->number);
    plan.outcomes.at(index) = outcome_from_record(r);
    ++done;
    if (plan.outcomes[index].status != "ok") {
      ++failed;
      std::fprintf(stderr, "case %s failed: %s\n", spec.cases[index].id.c_str(),
                   plan.outcomes[index].error.c_str());
    }
    write_summary(spec, plan.outcomes, out_dir);
  };
  if (ranks == 1) {
    // A single rank runs the cases itself.
    for (std::size_t i : queue) {
      record(to_json(case_record(spec.cases[i], run_case(spec, spec.cases[i], out_dir))));
      if (stop_requested()) break;
    }
  } else {
    int active = ranks - 1;
    while (active > 0) {
      int source = 0;
      const std::string text = receive_text(&source);
      if (!text.empty()) record(text);
      if (!queue.empty() && !stop_requested()) {
        int index = static_cast<int>(queue.front());
        queue.pop_front();
        MPI_Send(&index, 1, MPI_INT, source, kTagWork, MPI_COMM_WORLD);
      } else {
        int none = -1;
        MPI_Send(&none, 1, MPI_INT, source, kTagStop, MPI_COMM_WORLD);
        --active;
      }
    }
  }
  std::printf("sweep (MPI, %d ranks): %zu cases run, %zu failed; summary: %s/summary.csv\n", ranks,
              done, failed, out_dir.c_str());
  std::size_t not_ok = 0;
  for (const CaseOutcome& o : plan.outcomes) not_ok += o.status == "failed";
  return not_ok == 0 && queue.empty() ? 0 : 1;
}

void work(const SweepSpec& spec, const std::string& out_dir) {
  std::string report;
  while (true) {
    MPI_Send(report.data(), static_cast<int>(report.size()), MPI_CHAR, 0, kTagReady,
             MPI_COMM_WORLD);
    int index = -1;
    MPI_Status st;
    MPI_Recv(&index, 1, MPI_INT, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == kTagStop) return;
    const SweepCase& c = spec.cases.at(static_cast<std::size_t>(index));
    report = to_json(case_record(c, run_case(spec, c, out_dir)));
  }
}

}  // namespace

int run_sweep_mpi(const SweepSpec& spec, const std::string& out_dir,
                  const std::function<SweepPlan()>& plan) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  install_stop_handlers();
  int status = 0;
  SweepPlan p;
  if (rank == 0) {
    try {
      p = plan();
    } catch (const core::InputError& e) {
      std::fprintf(stderr, "icesim: %s\n", e.what());
      status = 2;
    }
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (status == 0) {
    if (rank == 0) {
      status = schedule(spec, out_dir, std::move(p), ranks);
    } else {
      work(spec, out_dir);
    }
  }
  // Every rank leaves with rank 0's verdict.
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return status;
}

#endif

}  // namespace icesim::tools
