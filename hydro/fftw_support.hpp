#pragma once
// Small RAII helpers around FFTW. The FFTW planner is not thread-safe (FFTW manual sec. 5.4), so
// every plan creation and destruction in icesim takes fftw_planner_mutex(); executing a plan is
// thread-safe.
#include <fftw3.h>

#include <cstddef>
#include <memory>
#include <mutex>

namespace icesim::hydro {

std::mutex& fftw_planner_mutex();

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
using FftwReal = std::unique_ptr<double[], FftwFree>;
using FftwComplex = std::unique_ptr<fftw_complex[], FftwFree>;

inline FftwReal fftw_real_buffer(std::size_t n) { return FftwReal(fftw_alloc_real(n)); }
inline FftwComplex fftw_complex_buffer(std::size_t n) { return FftwComplex(fftw_alloc_complex(n)); }

// Owns an fftw_plan; creation and destruction under the planner mutex.
class FftwPlan {
 public:
  FftwPlan() = default;
  template <class MakePlan>
  explicit FftwPlan(MakePlan&& make) {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan_ = make();
  }
  ~FftwPlan() {
    if (plan_ == nullptr) return;
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_destroy_plan(plan_);
  }
  FftwPlan(const FftwPlan&) = delete;
  FftwPlan& operator=(const FftwPlan&) = delete;
  fftw_plan get() const { return plan_; }

 private:
  fftw_plan plan_ = nullptr;
};

}  // namespace icesim::hydro
