#include "hydro/radiation_fit.hpp"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

std::string pair_label(int i, int j) {
  std::ostringstream s;  // (not operator+: GCC 12 -Wrestrict false positive)
  s << '(' << i + 1 << ',' << j + 1 << ')';
  return s.str();
}

// Normalised RMS error of the model's impulse response against the samples (see header).
double impulse_error(const RadiationPairModel& m, const RetardationFunction& k) {
  const std::vector<double> h = m.impulse_response(k.time_step_s, k.values.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    num += (h[i] - k.values[i]) * (h[i] - k.values[i]);
    den += k.values[i] * k.values[i];
  }
  return den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
}

// min Re K(jw) / max Re K(jw) over the check grid, or -inf if the asymptote C A B is positive.
double passivity_ratio(const RadiationPairModel& m, double w_max) {
  const double cab = m.c.dot(m.a * m.b);
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  constexpr int kPoints = 512;
  for (int p = 0; p <= kPoints; ++p) {
    const double w = w_max * static_cast<double>(p) / kPoints;
    const double re = m.frequency_response(w).real();
    lo = std::min(lo, re);
    hi = std::max(hi, re);
  }
  if (!(hi > 0.0)) return -std::numeric_limits<double>::infinity();
  if (cab > 0.0) return -std::numeric_limits<double>::infinity();
  return std::min(lo, 0.0) / hi;
}

}  // namespace

void RadiationFitOptions::validate() const {
  retardation.validate();
  if (min_order < 1 || max_order < min_order || max_order > 200) {
    throw core::InputError(
        "radiation_fit.max_order: expected 1 <= min_order <= max_order <= 200, "
        "got min_order " +
        std::to_string(min_order) + ", max_order " + std::to_string(max_order));
  }
  if (!std::isfinite(tolerance) || !(tolerance > 0.0)) {
    throw core::InputError("radiation_fit.tolerance: expected a positive number, got " +
                           std::to_string(tolerance));
  }
  if (max_hankel_size < max_order + 2) {
    throw core::InputError("radiation_fit.max_hankel_size: expected at least max_order + 2 = " +
                           std::to_string(max_order + 2) + ", got " +
                           std::to_string(max_hankel_size));
  }
  if (!std::isfinite(passivity_tolerance) || passivity_tolerance < 0.0) {
    throw core::InputError("radiation_fit.passivity_tolerance: expected a number >= 0, got " +
                           std::to_string(passivity_tolerance));
  }
  if (!std::isfinite(negligible_coupling) || negligible_coupling < 0.0) {
    throw core::InputError("radiation_fit.negligible_coupling: expected a number >= 0, got " +
                           std::to_string(negligible_coupling));
  }
}

RadiationPairModel fit_radiation_pair(const RetardationFunction& k, int force_dof, int velocity_dof,
                                      bool diagonal, const RadiationFitOptions& options) {
  options.validate();
  const std::string label = "radiation fit " + pair_label(force_dof, velocity_dof);
  const std::size_t nt = k.values.size();
  if (nt < 8 || !(k.time_step_s > 0.0)) {
    throw core::InputError(label + ": expected at least 8 samples of K(t)");
  }
  // Decimation so that the Hankel matrix has at most max_hankel_size rows.
  const std::size_t m_max = static_cast<std::size_t>(options.max_hankel_size);
  const std::size_t q =
      std::max<std::size_t>(1, (nt - 1 + 2 * (m_max - 1) - 1) / (2 * (m_max - 1)));
  const std::size_t n_avail = (nt - 1) / q + 1;
  const std::size_t m = std::min(m_max, (n_avail + 1) / 2);
  const double h = static_cast<double>(q) * k.time_step_s;
  Eigen::MatrixXd hankel(m, m);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) hankel(i, j) = k.values[(i + j) * q];  // H_ij = g_(i+j)
  }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(hankel, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (!(sv[0] > 0.0)) throw core::InputError(label + ": K(t) is identically zero");

  const int top = std::min<int>(options.max_order, static_cast<int>(m) - 2);
  const double w_check = std::numbers::pi / h;  // Nyquist frequency of the samples
  double best_error = std::numeric_limits<double>::infinity();
  int best_order = 0;
  int unstable = 0, not_passive = 0;
  int rank = top;
  for (int r = options.min_order; r <= top; ++r) {
    if (!(sv[r - 1] > 1e-13 * sv[0])) {  // beyond the numerical rank of the Hankel matrix
      rank = r - 1;
      break;
    }
    const Eigen::VectorXd s_half = sv.head(r).cwiseSqrt();
    const Eigen::MatrixXd obs = svd.matrixU().leftCols(r) * s_half.asDiagonal();  // O = U S^1/2
    const Eigen::MatrixXd ctr = s_half.asDiagonal() * svd.matrixV().leftCols(r).transpose();
    // Phi = O_up^+ O_down (Kung 1978, shift invariance of the observability matrix)
    const Eigen::MatrixXd phi =
        obs.topRows(m - 1).colPivHouseholderQr().solve(obs.bottomRows(m - 1));
    const Eigen::VectorXcd lambda = phi.eigenvalues();
    bool ok = true;
    for (Eigen::Index e = 0; e < lambda.size(); ++e) {
      const bool on_negative_axis =
          lambda[e].real() <= 0.0 && std::abs(lambda[e].imag()) <= 1e-12 * std::abs(lambda[e]);
      if (!(std::abs(lambda[e]) < 1.0) || on_negative_axis) ok = false;
    }
    if (!ok) {
      ++unstable;
      continue;
    }
    RadiationPairModel model;
    model.force_dof = force_dof;
    model.velocity_dof = velocity_dof;
    model.a = phi.log() / h;  // A = log(Phi) / h   (exact at the samples, see header)
    model.b = ctr.col(0);
    model.c = obs.row(0);
    model.d = 0.0;
    if (!model.a.allFinite()) {
      ++unstable;
      continue;
    }
    const Eigen::VectorXcd ev = model.a.eigenvalues();
    if ((ev.real().array() >= 0.0).any()) {
      ++unstable;
      continue;
    }
    model.fit_error = impulse_error(model, k);
    if (diagonal && passivity_ratio(model, w_check) < -options.passivity_tolerance) {
      ++not_passive;
      continue;
    }
    if (model.fit_error < best_error) {
      best_error = model.fit_error;
      best_order = r;
    }
    if (model.fit_error <= options.tolerance) return model;
  }
  std::ostringstream s;
  s << label << ": no stable" << (diagonal ? ", passive" : "") << " model of order "
    << options.min_order << ".." << top << " reached the tolerance " << options.tolerance;
  if (best_order > 0) {
    s << " (best normalised error " << best_error << " at order " << best_order << ")";
  }
  s << "; " << unstable << " orders were unstable or had no real logarithm";
  if (diagonal) s << ", " << not_passive << " were not passive";
  if (rank < top) s << ", orders above the numerical rank " << rank << " were not tried";
  s << ". Raise radiation_fit.max_order or radiation_fit.tolerance, or check B(w) and the "
       "retardation duration";
  throw core::RunError(s.str());
}

std::vector<RadiationPairModel> fit_radiation_models(HydroDatabase& db,
                                                     const RadiationFitOptions& options) {
  options.validate();
  db.validate();
  if (db.num_frequencies() < 2) {
    throw core::InputError("radiation fit: the database needs at least 2 frequencies");
  }
  RetardationTransform transform(options.retardation);
  std::vector<double> peak(6, 0.0);
  for (int i = 0; i < 6; ++i) {
    for (const auto& b : db.radiation_damping) peak[i] = std::max(peak[i], std::abs(b(i, i)));
  }
  const double peak_all = *std::max_element(peak.begin(), peak.end());
  std::vector<RadiationPairModel> models;
  core::Mat6 a_inf = db.added_mass_inf;
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      const std::vector<double> b = db.damping_curve(i, j);
      const std::vector<double> bt = db.damping_curve(j, i);  // B_ji: differs at forward speed
      double bmax = 0.0;
      for (std::size_t n = 0; n < b.size(); ++n)
        bmax = std::max({bmax, std::abs(b[n]), std::abs(bt[n])});
      const double scale =
          (peak[i] > 0.0 && peak[j] > 0.0) ? std::sqrt(peak[i] * peak[j]) : peak_all;
      const bool significant = bmax > options.negligible_coupling * scale && bmax > 0.0;
      RetardationFunction k;
      if (significant || !db.has_added_mass_inf) k = transform.compute(db.omega_rad_s, b);
      if (!db.has_added_mass_inf) {
        const std::vector<double> a = db.added_mass_curve(i, j);
        a_inf(i, j) = a_inf(j, i) = estimate_added_mass_inf(db.omega_rad_s, a, k);
      }
      if (!significant) continue;
      RadiationPairModel model = fit_radiation_pair(k, i, j, i == j, options);
      models.push_back(model);
      if (i == j) continue;
      // B_ji(w) = B_ij(w) at zero speed; at forward speed (STF 1970) they differ: fit B_ji alone.
      double asym = 0.0;
      for (std::size_t n = 0; n < b.size(); ++n) asym = std::max(asym, std::abs(bt[n] - b[n]));
      if (asym > 1e-9 * bmax) {
        models.push_back(
            fit_radiation_pair(transform.compute(db.omega_rad_s, bt), j, i, false, options));
      } else {
        model.force_dof = j;
        model.velocity_dof = i;
        models.push_back(std::move(model));
      }
    }
  }
  if (!db.has_added_mass_inf) {
    db.added_mass_inf = a_inf;
    db.has_added_mass_inf = true;
  }
  db.radiation_models = models;
  return models;
}

}  // namespace icesim::hydro
