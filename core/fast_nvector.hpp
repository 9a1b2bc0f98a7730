#pragma once
// A serial N_Vector for SUNDIALS 6.4 compiled with icesim's own flags.
//
// Why: the Debian SUNDIALS 6.4 libraries are built without optimisation, so their serial vector
// costs ~18 ns per state per step (DESIGN.md, Scale). This vector supplies every operation of the
// SUNDIALS N_Vector API (standard, fused, vector-array and local reductions) as tight loops the
// compiler vectorises, so no operation falls back to SUNDIALS's generic loops.
//
// Every operation performs the same floating-point operations in the same order as
// N_Vector_Serial with its fused operations enabled (SUNDIALS 6.4.1, src/nvector/serial), so an
// integrator gives bit-identical results with either vector. Sums (dot products, norms) are
// therefore accumulated sequentially by default (FastNVectorOptions::blocked_sums trades that
// identity for speed); element-wise work and the max/min searches are vectorised.
//
// The vector's data is one contiguous array of doubles, either owned (allocated 64-byte aligned)
// or wrapping caller memory that must outlive the vector. N_VGetVectorID gives
// SUNDIALS_NVEC_CUSTOM unless FastNVectorId::kSerial is asked for (see below).
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include <span>

namespace icesim::core {

// What N_VGetVectorID reports. SUNDIALS 6.4's direct linear solvers (SUNLinSol_Dense, _Band,
// _KLU, _LapackDense) and the dense/band matrix-vector products accept only vectors whose ID is
// SERIAL, OPENMP or PTHREADS and refuse CUSTOM ones. kSerial lets those work: the vector's content
// begins with the same fields as N_VectorContent_Serial (length, own_data, data), so even code
// using the NV_DATA_S macros finds the data. Clones keep the ID of their template.
enum class FastNVectorId { kCustom, kSerial };

struct FastNVectorOptions {
  FastNVectorId id = FastNVectorId::kCustom;
  // false (default): sums (dot products, norms) in index order, bit-identical to
  // N_Vector_Serial. true: sums over 8 interleaved partial sums combined pairwise, about 3x
  // faster; the result is the same on every machine but differs from the serial vector in the
  // last bits (|difference| <= 2 gamma_n sum |terms|, gamma_n = n u / (1 - n u), Higham, Accuracy
  // and Stability of Numerical Algorithms, 2nd ed., sec. 4.2). ARKODE takes a WRMS norm every
  // step even at fixed step (its "too much accuracy" check), so this matters for ERKStep too.
  bool blocked_sums = false;
};

// A new vector of `length` doubles owned by the vector (contents uninitialised, like
// N_VNew_Serial). Throws core::InputError for a negative length and core::RunError if memory or
// the SUNDIALS vector cannot be allocated. Free with N_VDestroy (or hold it in FastNVector).
N_Vector make_fast_nvector(sunindextype length, SUNContext ctx,
                           const FastNVectorOptions& options = {});

// A vector that views `data[0..length)` owned by the caller (not freed by N_VDestroy). Clones of
// it own their data. Throws like make_fast_nvector, and core::InputError for a null `data` with
// a positive length.
N_Vector wrap_fast_nvector(double* data, sunindextype length, SUNContext ctx,
                           const FastNVectorOptions& options = {});

// True if `v` is a vector made by this file (or a clone of one).
bool is_fast_nvector(N_Vector v);

// The data pointer and length of a fast vector. Throw core::RunError if `v` is not one.
double* fast_nvector_data(N_Vector v);
sunindextype fast_nvector_length(N_Vector v);

// Owns one fast vector (N_VDestroy on destruction). Move-only.
class FastNVector {
 public:
  FastNVector() = default;
  FastNVector(sunindextype length, SUNContext ctx, const FastNVectorOptions& options = {});
  // Wraps caller memory (see wrap_fast_nvector).
  static FastNVector wrap(double* data, sunindextype length, SUNContext ctx,
                          const FastNVectorOptions& options = {});
  // Takes ownership of an existing fast vector; throws core::RunError if it is not one.
  static FastNVector adopt(N_Vector v);

  FastNVector(const FastNVector&) = delete;
  FastNVector& operator=(const FastNVector&) = delete;
  FastNVector(FastNVector&& other) noexcept;
  FastNVector& operator=(FastNVector&& other) noexcept;
  ~FastNVector();

  N_Vector get() const { return v_; }
  operator N_Vector() const { return v_; }  // NOLINT: implicit use in SUNDIALS calls is the point
  double* data() const;
  sunindextype size() const;
  std::span<double> span() const;
  // Gives up ownership; the caller must N_VDestroy the result.
  N_Vector release();

 private:
  explicit FastNVector(N_Vector v) : v_(v) {}
  N_Vector v_ = nullptr;
};

}  // namespace icesim::core
