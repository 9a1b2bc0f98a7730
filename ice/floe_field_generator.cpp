#include "ice/floe_field_generator.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <span>
#include <string>

#include "core/errors.hpp"

namespace icesim::ice {

double uniform01(std::uint64_t raw_draw) {
  return static_cast<double>(raw_draw >> 11) * 0x1.0p-53;  // 53 random mantissa bits
}

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

[[noreturn]] void bad(const std::string& key, const std::string& expected, double got) {
  throw core::InputError("ice.field." + key + ": expected " + expected + ", got " + num(got));
}

double area_of_diameter(double d) { return 0.25 * std::numbers::pi * d * d; }

}  // namespace

void FloeFieldParams::validate() const {
  const auto positive = [](const char* key, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) bad(key, "a positive number", v);
  };
  positive("width", width_m);
  positive("length", length_m);
  if (!(concentration >= 0.01 && concentration <= 0.90)) {
    bad("concentration", "an area fraction between 0.01 and 0.90", concentration);
  }
  positive("thickness", thickness_m);
  if (!(thickness_spread >= 0.0 && thickness_spread < 1.0)) {
    bad("thickness_spread", "a fraction in [0, 1)", thickness_spread);
  }
  double max_size = 0.0, mean_area = 0.0;
  if (size_classes.empty()) {
    positive("floe_size", floe_size_m);
    if (!(size_spread >= 0.0 && size_spread < 1.0)) {
      bad("size_spread", "a fraction in [0, 1)", size_spread);
    }
    max_size = floe_size_m * (1.0 + size_spread);
    mean_area = area_of_diameter(floe_size_m);
  } else {
    double sum = 0.0;
    for (std::size_t k = 0; k < size_classes.size(); ++k) {
      const FloeSizeClass& c = size_classes[k];
      const std::string key = "size_classes[" + std::to_string(k) + "].";
      if (!(c.fraction > 0.0 && c.fraction <= 1.0))
        bad(key + "fraction", "a fraction in (0, 1]", c.fraction);
      if (!(c.min_size_m > 0.0) || !std::isfinite(c.min_size_m)) {
        bad(key + "min_size", "a positive number", c.min_size_m);
      }
      if (!(c.max_size_m >= c.min_size_m) || !std::isfinite(c.max_size_m)) {
        bad(key + "max_size", "a number >= min_size (" + num(c.min_size_m) + ")", c.max_size_m);
      }
      sum += c.fraction;
      max_size = std::max(max_size, c.max_size_m);
      mean_area = std::max(mean_area, area_of_diameter(c.min_size_m));
    }
    if (std::abs(sum - 1.0) > 1e-6) bad("size_classes", "fractions that sum to 1", sum);
  }
  const double ice_area = concentration * width_m * length_m;
  if (area_of_diameter(max_size) > ice_area) {
    throw core::InputError("ice.field.width, ice.field.length: the field (" + num(width_m) +
                           " m x " + num(length_m) + " m at concentration " + num(concentration) +
                           ") cannot hold a floe of size " + num(max_size) + " m");
  }
  if (ice_area / mean_area > 2.0e7) {
    throw core::InputError(
        "ice.field.floe_size: expected at most 2e7 floes in the field, got about " +
        num(ice_area / mean_area));
  }
}

namespace {

// Power (Laguerre) diagram of weighted sites restricted to the field rectangle. The cell of
// site i is {x : |x - p_i|^2 - w_i <= |x - p_j|^2 - w_j for all j} (Aurenhammer 1987), an
// intersection of half-planes, built by clipping the rectangle against the neighbours found in a
// uniform grid, ring by ring, until no further site can reach the cell.
class PowerDiagram {
 public:
  PowerDiagram(double width, double length, std::span<const double> x, std::span<const double> y)
      : width_(width), length_(length), x_(x), y_(y) {
    const std::size_t n = x.size();
    const double h = std::sqrt(width * length / static_cast<double>(n));
    gx_ = std::max<long>(1, static_cast<long>(std::ceil(width / h)));
    gy_ = std::max<long>(1, static_cast<long>(std::ceil(length / h)));
    hx_ = width / static_cast<double>(gx_);
    hy_ = length / static_cast<double>(gy_);
    // Counting sort of the sites into grid buckets (compressed rows).
    bucket_begin_.assign(static_cast<std::size_t>(gx_ * gy_) + 1, 0);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = grid_index(x[i], y[i]);
      ++bucket_begin_[cell_of_[i] + 1];
    }
    for (std::size_t c = 1; c < bucket_begin_.size(); ++c) bucket_begin_[c] += bucket_begin_[c - 1];
    bucket_sites_.resize(n);
    std::vector<std::size_t> fill(bucket_begin_.begin(), bucket_begin_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) bucket_sites_[fill[cell_of_[i]]++] = i;
    area_.resize(n);
    cx_.resize(n);
    cy_.resize(n);
    begin_.resize(n + 1);
  }

  void compute(std::span<const double> w) {
    const std::size_t n = x_.size();
    const double w_max = *std::max_element(w.begin(), w.end());
    vx_.clear();
    vy_.clear();
    label_.clear();
    begin_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      build_cell(i, w, w_max);
      begin_[i + 1] = vx_.size();
    }
  }

  std::size_t size() const { return x_.size(); }
  double area(std::size_t i) const { return area_[i]; }
  const std::vector<double>& areas() const { return area_; }
  double centroid_x(std::size_t i) const { return cx_[i]; }
  double centroid_y(std::size_t i) const { return cy_[i]; }
  void cell(std::size_t i, core::Polygon2& out) const {
    out.clear();
    for (std::size_t k = begin_[i]; k < begin_[i + 1]; ++k) out.emplace_back(vx_[k], vy_[k]);
  }

  // Jacobian of the cell areas with respect to the weights: raising w_i by dw moves the shared
  // edge of length L_ij by dw / (2 |p_i - p_j|) towards j, so dA_i/dw_j = -L_ij / (2 |p_i - p_j|)
  // and dA_i/dw_i = sum_j L_ij / (2 |p_i - p_j|) (e.g. Kitagawa, Merigot & Thibert 2019, eq. 2.6).
  void jacobian(std::vector<Eigen::Triplet<double>>& t) const {
    t.clear();
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const std::size_t b = begin_[i], e = begin_[i + 1];
      for (std::size_t k = b; k < e; ++k) {
        const long j = label_[k];
        if (j < 0 || static_cast<std::size_t>(j) <= i) continue;  // boundary or counted by j
        const std::size_t k1 = k + 1 < e ? k + 1 : b;
        const double len = std::hypot(vx_[k1] - vx_[k], vy_[k1] - vy_[k]);
        if (len == 0.0) continue;
        const auto ju = static_cast<std::size_t>(j);
        const double c = len / (2.0 * std::hypot(x_[ju] - x_[i], y_[ju] - y_[i]));
        const auto ii = static_cast<int>(i), jj = static_cast<int>(j);
        t.emplace_back(ii, jj, -c);
        t.emplace_back(jj, ii, -c);
        t.emplace_back(ii, ii, c);
        t.emplace_back(jj, jj, c);
      }
    }
  }

 private:
  std::size_t grid_index(double x, double y) const {
    const long ix = std::clamp(static_cast<long>(x / hx_), 0L, gx_ - 1);
    const long iy = std::clamp(static_cast<long>(y / hy_), 0L, gy_ - 1);
    return static_cast<std::size_t>(iy * gx_ + ix);
  }

  // Sutherland-Hodgman clip that also carries, per vertex, the label of the edge leaving it
  // (the neighbour that made the edge, or -1 for the field boundary).
  void clip(const core::Vec2& normal, double offset, long new_label) {
    next_.clear();
    next_label_.clear();
    const std::size_t m = poly_.size();
    for (std::size_t k = 0; k < m; ++k) {
      const core::Vec2& p = poly_[k];
      const core::Vec2& q = poly_[k + 1 < m ? k + 1 : 0];
      const double dp = normal.dot(p) - offset;
      const double dq = normal.dot(q) - offset;
      if (dp <= 0.0) {
        next_.push_back(p);
        next_label_.push_back(label_poly_[k]);
        if (dq > 0.0) {
          next_.push_back(p + dp / (dp - dq) * (q - p));
          next_label_.push_back(new_label);
        }
      } else if (dq <= 0.0) {
        next_.push_back(p + dp / (dp - dq) * (q - p));
        next_label_.push_back(label_poly_[k]);
      }
    }
    poly_.swap(next_);
    label_poly_.swap(next_label_);
  }

  void build_cell(std::size_t i, std::span<const double> w, double w_max) {
    const double px = x_[i], py = y_[i];
    // Work relative to the site for precision.
    poly_.clear();
    label_poly_.clear();
    poly_.emplace_back(-px, -py);
    poly_.emplace_back(width_ - px, -py);
    poly_.emplace_back(width_ - px, length_ - py);
    poly_.emplace_back(-px, length_ - py);
    label_poly_.assign(4, -1);
    const long cx = static_cast<long>(cell_of_[i] % static_cast<std::size_t>(gx_));
    const long cy = static_cast<long>(cell_of_[i] / static_cast<std::size_t>(gx_));
    const double margin = std::max(
        0.0,
        std::min({px - static_cast<double>(cx) * hx_, static_cast<double>(cx + 1) * hx_ - px,
                  py - static_cast<double>(cy) * hy_, static_cast<double>(cy + 1) * hy_ - py}));
    const double h_min = std::min(hx_, hy_);
    for (long r = 0;; ++r) {
      if (r > 0) {
        if (r > gx_ && r > gy_) break;
        double r2 = 0.0;
        for (const core::Vec2& v : poly_) r2 = std::max(r2, v.squaredNorm());
        // A site at distance d can cut the cell only if (d - R)^2 - w_j < R^2 - w_i for some
        // point of the cell (|x - p_i| <= R), i.e. d < R + sqrt(R^2 + w_j - w_i).
        const double reach = std::sqrt(r2) + std::sqrt(std::max(0.0, r2 + w_max - w[i]));
        if (static_cast<double>(r - 1) * h_min + margin > reach) break;
      }
      for (long iy = cy - r; iy <= cy + r; ++iy) {
        if (iy < 0 || iy >= gy_) continue;
        const bool full_row = (iy == cy - r || iy == cy + r);
        const long step = full_row ? 1 : std::max<long>(1, 2 * r);
        for (long ix = cx - r; ix <= cx + r; ix += step) {
          if (ix < 0 || ix >= gx_) continue;
          const auto b = static_cast<std::size_t>(iy * gx_ + ix);
          for (std::size_t s = bucket_begin_[b]; s < bucket_begin_[b + 1]; ++s) {
            const std::size_t j = bucket_sites_[s];
            if (j == i) continue;
            const core::Vec2 d(x_[j] - px, y_[j] - py);
            const double dd = d.squaredNorm();
            if (dd == 0.0) continue;
            const double len = std::sqrt(dd);
            // Power bisector relative to p_i: 2 x.d <= |d|^2 + w_i - w_j.
            const core::Vec2 normal = d / len;
            const double offset = (dd + w[i] - w[j]) / (2.0 * len);
            double reach = -INFINITY;
            for (const core::Vec2& v : poly_) reach = std::max(reach, normal.dot(v));
            if (reach <= offset) continue;
            clip(normal, offset, static_cast<long>(j));
          }
        }
      }
      if (poly_.size() < 3) break;
    }
    // Area and centroid by the shoelace formula (Steger 1996), then back to global coordinates.
    double a2 = 0.0, sx = 0.0, sy = 0.0;
    const std::size_t m = poly_.size();
    for (std::size_t k = 0; m >= 3 && k < m; ++k) {
      const core::Vec2& p = poly_[k];
      const core::Vec2& q = poly_[k + 1 < m ? k + 1 : 0];
      const double c = p.x() * q.y() - q.x() * p.y();
      a2 += c;
      sx += (p.x() + q.x()) * c;
      sy += (p.y() + q.y()) * c;
    }
    area_[i] = 0.5 * a2;
    cx_[i] = px + (a2 > 0.0 ? sx / (3.0 * a2) : 0.0);
    cy_[i] = py + (a2 > 0.0 ? sy / (3.0 * a2) : 0.0);
    if (m < 3 || !(a2 > 0.0)) {
      area_[i] = 0.0;
      return;
    }
    for (std::size_t k = 0; k < m; ++k) {
      vx_.push_back(poly_[k].x() + px);
      vy_.push_back(poly_[k].y() + py);
      label_.push_back(label_poly_[k]);
    }
  }

  double width_, length_;
  std::span<const double> x_, y_;
  long gx_ = 1, gy_ = 1;
  double hx_ = 1.0, hy_ = 1.0;
  std::vector<std::size_t> bucket_begin_, bucket_sites_, cell_of_;
  // Results: per-cell area and centroid, vertices in compressed rows with edge labels.
  std::vector<double> area_, cx_, cy_;
  std::vector<std::size_t> begin_;
  std::vector<double> vx_, vy_;
  std::vector<long> label_;
  // Workspace, reused for every cell.
  core::Polygon2 poly_, next_;
  std::vector<long> label_poly_, next_label_;
};

struct SampledFloe {
  double area_m2;
  double min_size_m;
  double max_size_m;
};

std::vector<SampledFloe> sample_sizes(const FloeFieldParams& p, std::mt19937_64& rng) {
  const double ice_area = p.concentration * p.width_m * p.length_m;
  // Class probabilities per floe drawn: by number directly, by area weighted by 1 / E[A].
  std::vector<double> cumulative;
  if (!p.size_classes.empty()) {
    double sum = 0.0;
    for (const FloeSizeClass& c : p.size_classes) {
      // E[D^2] for D uniform on [a, b] is (a^2 + a b + b^2) / 3.
      const double mean_d2 = (c.min_size_m * c.min_size_m + c.min_size_m * c.max_size_m +
                              c.max_size_m * c.max_size_m) /
                             3.0;
      sum += p.size_class_basis == SizeClassBasis::kNumber ? c.fraction : c.fraction / mean_d2;
      cumulative.push_back(sum);
    }
    for (double& c : cumulative) c /= sum;
  }
  std::vector<SampledFloe> floes;
  double total = 0.0;
  while (total < ice_area) {
    double lo, hi;
    if (p.size_classes.empty()) {
      lo = p.floe_size_m * (1.0 - p.size_spread);
      hi = p.floe_size_m * (1.0 + p.size_spread);
    } else {
      const double u = uniform01(rng());
      std::size_t k = 0;
      while (k + 1 < cumulative.size() && u >= cumulative[k]) ++k;
      lo = p.size_classes[k].min_size_m;
      hi = p.size_classes[k].max_size_m;
    }
    const double d = lo + (hi - lo) * uniform01(rng());
    floes.push_back({area_of_diameter(d), lo, hi});
    total += floes.back().area_m2;
  }
  // Keep the last floe only if that brings the total closer to the target.
  if (floes.size() > 1 && total - ice_area > ice_area - (total - floes.back().area_m2)) {
    total -= floes.back().area_m2;
    floes.pop_back();
  }
  // Scale all areas by the common factor that meets the target exactly (a fraction of one floe's
  // area spread over all), keeping every size inside its range.
  const double f = ice_area / total;
  for (SampledFloe& s : floes) {
    const double d =
        std::clamp(std::sqrt(4.0 * s.area_m2 * f / std::numbers::pi), s.min_size_m, s.max_size_m);
    s.area_m2 = area_of_diameter(d);
  }
  return floes;
}

}  // namespace

GeneratedFloeField generate_floe_field(const FloeFieldParams& p) {
  p.validate();
  std::mt19937_64 rng(p.seed);
  const std::vector<SampledFloe> floes = sample_sizes(p, rng);
  const std::size_t n = floes.size();
  const double field_area = p.width_m * p.length_m;

  // Sites: a jittered grid with n occupied cells out of nx * ny >= n chosen at random.
  const auto nx = static_cast<std::size_t>(
      std::max(1.0, std::round(std::sqrt(static_cast<double>(n) * p.width_m / p.length_m))));
  const std::size_t ny = (n + nx - 1) / nx;
  std::vector<std::size_t> slots(nx * ny);
  for (std::size_t k = 0; k < slots.size(); ++k) slots[k] = k;
  for (std::size_t k = 0; k < n; ++k) {  // partial Fisher-Yates shuffle
    const std::size_t pick =
        k + static_cast<std::size_t>(uniform01(rng()) * static_cast<double>(slots.size() - k));
    std::swap(slots[k], slots[std::min(pick, slots.size() - 1)]);
  }
  constexpr double kJitter = 0.8;  // of a grid cell: irregular cells, sites kept apart
  std::vector<double> sx(n), sy(n);
  const double hx = p.width_m / static_cast<double>(nx), hy = p.length_m / static_cast<double>(ny);
  for (std::size_t k = 0; k < n; ++k) {
    const double ix = static_cast<double>(slots[k] % nx), iy = static_cast<double>(slots[k] / nx);
    sx[k] = (ix + 0.5 + kJitter * (uniform01(rng()) - 0.5)) * hx;
    sy[k] = (iy + 0.5 + kJitter * (uniform01(rng()) - 0.5)) * hy;
  }
  // Number the sites row by row (bands one search-grid cell high) so that neighbours are close in
  // memory; the sampled sizes are independent of position, so any numbering keeps them random.
  {
    const double band = std::sqrt(field_area / static_cast<double>(n));
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double ra = std::floor(sy[a] / band), rb = std::floor(sy[b] / band);
      return ra < rb || (ra == rb && (sx[a] < sx[b] || (sx[a] == sx[b] && sy[a] < sy[b])));
    });
    std::vector<double> ox(n), oy(n);
    for (std::size_t k = 0; k < n; ++k) {
      ox[k] = sx[order[k]];
      oy[k] = sy[order[k]];
    }
    sx.swap(ox);
    sy.swap(oy);
  }

  // Target cell areas: floe area / achieved-by-sampling concentration, summing to the field.
  double floe_area_sum = 0.0;
  for (const SampledFloe& f : floes) floe_area_sum += f.area_m2;
  Eigen::VectorXd target(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    target[static_cast<Eigen::Index>(i)] = floes[i].area_m2 * field_area / floe_area_sum;
  }

  // Damped Newton iteration on the power weights (Kitagawa, Merigot & Thibert 2019, Algorithm 1)
  // until every cell has its target area.
  PowerDiagram diagram(p.width_m, p.length_m, sx, sy);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  const auto residual = [&]() {
    Eigen::VectorXd r(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      r[static_cast<Eigen::Index>(i)] = target[static_cast<Eigen::Index>(i)] - diagram.area(i);
    }
    return r;
  };
  const auto max_rel = [&](const Eigen::VectorXd& r) {
    return (r.array().abs() / target.array()).maxCoeff();
  };
  diagram.compute({w.data(), n});
  Eigen::VectorXd r = residual();
  const double min_area_floor =
      0.5 * std::min(target.minCoeff(),
                     *std::min_element(diagram.areas().begin(), diagram.areas().end()));
  constexpr double kTolerance = 1e-3;  // relative cell-area error at which Newton stops
  constexpr int kMaxIterations = 30;
  int iterations = 0;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> jac(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  while (n > 1 && iterations < kMaxIterations && max_rel(r) > kTolerance) {
    ++iterations;
    diagram.jacobian(triplets);
    // A tiny diagonal shift removes the constant null space of the Laplacian-like Jacobian.
    const double shift = 1e-10 * (target.sum() / static_cast<double>(n));
    for (std::size_t i = 0; i < n; ++i)
      triplets.emplace_back(static_cast<int>(i), static_cast<int>(i), shift);
    jac.setFromTriplets(triplets.begin(), triplets.end());
    cg.setTolerance(1e-3);
    cg.setMaxIterations(4 * static_cast<Eigen::Index>(std::sqrt(static_cast<double>(n))) + 200);
    cg.compute(jac);
    const Eigen::VectorXd step = cg.solve(r);
    const double r_norm = r.norm();
    bool accepted = false;
    for (double alpha = 1.0; alpha > 1e-4; alpha *= 0.5) {
      const Eigen::VectorXd w_try = w + alpha * step;
      diagram.compute({w_try.data(), n});
      const double min_area = *std::min_element(diagram.areas().begin(), diagram.areas().end());
      const Eigen::VectorXd r_try = residual();
      if (min_area >= min_area_floor && r_try.norm() <= (1.0 - 0.5 * alpha) * r_norm) {
        w = w_try;
        r = r_try;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      diagram.compute({w.data(), n});
      r = residual();
      break;
    }
  }

  // Floes: each cell shrunk about its centroid to the sampled floe area.
  constexpr double kMaxShrink = 0.98;  // keeps a gap between neighbours even for a short cell
  GeneratedFloeField out;
  FloeFieldStats& st = out.stats;
  out.field.reserve(n, 7 * n);
  core::Polygon2 cell;
  double area_sum = 0.0, d_sum = 0.0, d2_sum = 0.0, t_sum = 0.0;
  st.min_size_m = INFINITY;
  st.max_size_m = 0.0;
  const double min_edge = 1e-7 * std::sqrt(field_area / static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double thickness =
        p.thickness_m * (1.0 + p.thickness_spread * (2.0 * uniform01(rng()) - 1.0));
    diagram.cell(i, cell);
    core::remove_degenerate_vertices(cell, min_edge);
    if (cell.size() < 3) {
      ++st.undersized_count;
      continue;
    }
    const core::Vec2 c(diagram.centroid_x(i), diagram.centroid_y(i));
    double s = std::sqrt(floes[i].area_m2 / diagram.area(i));
    if (s > kMaxShrink) {
      s = kMaxShrink;
      ++st.undersized_count;
    }
    for (core::Vec2& v : cell) v = c + s * (v - c);
    const double a = core::signed_area(cell);
    const double d = std::sqrt(4.0 * a / std::numbers::pi);
    out.field.add_floe(cell, thickness);
    area_sum += a;
    d_sum += d;
    d2_sum += d * d;
    t_sum += thickness;
    st.min_size_m = std::min(st.min_size_m, d);
    st.max_size_m = std::max(st.max_size_m, d);
  }
  st.floe_count = out.field.size();
  st.target_concentration = p.concentration;
  st.achieved_concentration = area_sum / field_area;
  const double m = static_cast<double>(std::max<std::size_t>(1, st.floe_count));
  st.mean_size_m = d_sum / m;
  st.std_size_m = std::sqrt(std::max(0.0, d2_sum / m - st.mean_size_m * st.mean_size_m));
  st.mean_thickness_m = t_sum / m;
  st.newton_iterations = iterations;
  st.max_relative_cell_area_error = max_rel(r);
  return out;
}

}  // namespace icesim::ice
