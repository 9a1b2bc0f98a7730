#pragma once
// Identification of radiation state-space models from the retardation function by Kung's
// Hankel-SVD realisation (Kung 1978; Kristiansen, Egeland & Perez 2005 / Kristiansen & Egeland
// 2003; Taghipour, Perez & Moan 2008):
//   1. sample g_k = K(k h), h = q dt (q >= 1 decimates to keep the Hankel matrix small);
//   2. Hankel matrix H_ik = g_(i+k), i, k = 0..m-1; SVD H = U S V^T;
//   3. for order r: O = U_r S_r^(1/2), R = S_r^(1/2) V_r^T, so that g_k = c Phi^k b with
//      c = first row of O, b = first column of R, Phi = O_up^+ O_down (shift invariance);
//   4. continuous time by the matrix logarithm A = log(Phi) / h, B = b, C = c, D = 0, which keeps
//      the impulse response exact at the samples: C exp(A k h) B = c Phi^k b (a bilinear/Tustin
//      map would not; it preserves the frequency response at w = 0 only). A Phi with an eigenvalue
//      on the closed negative real axis has no real logarithm; such orders are skipped.
// Order choice: the lowest order in [min_order, max_order] whose model is stable, passive (for
// diagonal pairs) and whose normalised RMS error of K(t),
//   e = sqrt( sum_k (K_model(t_k) - K(t_k))^2 / sum_k K(t_k)^2 ),  t_k = k dt over [0, T],
// is at most `tolerance`. If no order qualifies the fit is refused (core::RunError naming the pair,
// the best error reached and the options to change).
// Passivity (diagonal pairs, Re K(jw) = B_ii(w) >= 0): checked on 512 frequencies spanning
// [0, pi/h] and asymptotically (Re K(jw) -> -C A B / w^2 as w -> inf, so C A B <= 0 is required).
// An order whose min Re K(jw) is below -passivity_tolerance * max Re K(jw) is not passive and is
// skipped, so the next order is tried; nothing is altered after the fit.
#include <vector>

#include "hydro/hydro_database.hpp"
#include "hydro/radiation_state_space.hpp"
#include "hydro/retardation_function.hpp"

namespace icesim::hydro {

struct RadiationFitOptions {
  RetardationOptions retardation;  // K(t) sampling: dt and duration T
  int min_order = 2;
  int max_order = 12;
  double tolerance = 0.02;            // normalised RMS error of K(t), see above
  int max_hankel_size = 100;          // m: rows (= columns) of the Hankel matrix
  double passivity_tolerance = 1e-3;  // allowed negative Re K(jw), relative to its maximum
  double negligible_coupling = 1e-6;  // pair (i, j) skipped if max|B_ij| <= this * sqrt(max
                                      // B_ii max B_jj) (or the largest diagonal if either is 0)
  // Throws core::InputError naming "radiation_fit.<key>".
  void validate() const;
};

// Fits one pair from its retardation function. `diagonal` enables the passivity check.
RadiationPairModel fit_radiation_pair(const RetardationFunction& k, int force_dof, int velocity_dof,
                                      bool diagonal, const RadiationFitOptions& options = {});

// Fits every DOF pair of the database with non-negligible damping, storing the models in
// db.radiation_models (replacing any there) and returning them. Since B is symmetric, (j, i)
// receives a copy of the (i, j) model. If the database has no A_inf, it is estimated from A(w) and
// K(t) by Ogilvie's relation (estimate_added_mass_inf) and stored (has_added_mass_inf = true).
std::vector<RadiationPairModel> fit_radiation_models(HydroDatabase& db,
                                                     const RadiationFitOptions& options = {});

}  // namespace icesim::hydro
