// The cable's own solver of the IMEX stage systems (Block::implicit_setup / implicit_solve).
//
// The implicit part (CableBlock::implicit_derivatives) is, per free node i,
//   dx_i/dt = v_i,  dv_i/dt = M_i^{-1} F_i(x_{i-1}, x_i, x_{i+1}, v_{i-1}, v_i, v_{i+1}),
// with F_i the axial segment forces (Hall & Goupee 2015, eqs. 2-3), the seabed reaction and the
// drag, M_i the node's mass matrix with added mass. Its Jacobian is J = [[0, I], [A, B]] with
// A = M^{-1} dF/dx and B = M^{-1} dF/dv block tridiagonal in the nodes (3x3 blocks). The stage
// system (I - gamma J) z = b, z = (zx, zv), b = (bx, bv), reads zx - gamma zv = bx and
// zv - gamma (A zx + B zv) = bv; eliminating zv = (zx - bx) / gamma gives
//   (I - gamma B - gamma^2 A) zx = bx + gamma bv - gamma B bx,
// i.e. M^{-1} (M - gamma C - gamma^2 K) zx = ..., block tridiagonal in the node positions, solved
// by the block Thomas algorithm (gear/block_tridiagonal.hpp) in O(nodes). A prescribed node has
// zero implicit derivatives, so its rows are identity (zx = bx, zv = bv); writing
// c = bx - gamma bv for it and c = bx for a free node, zv = (zx - c) / gamma holds for every
// node and the free rows read (I - gamma B - gamma^2 A) zx = bx + gamma bv - gamma B c.
//
// The segment force f = T q (q the unit vector from node j to j+1, l its length, l0 unstretched;
// T = EA e + r(e) c de/dt, e = l / l0 - 1, zero when slack or when T would be negative) has the
// derivatives (the tangent stiffness of a truss element, Crisfield 1991, Non-linear Finite
// Element Analysis of Solids and Structures, vol. 1, eqs. 3.20-3.23, with the damping added):
//   df/dd  = q (dT/dd)^T + (T / l) (I - q q^T),     d = x_{j+1} - x_j,
//   dT/dd  = (EA / l0) q + c [r'(e) (de/dt) q / l0 + r(e) (I - q q^T) dv / (l0 l)]
//            (- c r(e) rate q / l0^2 for the winch's top segment, whose l0 changes at `rate`),
//   df/ddv = r(e) (c / l0) q q^T,                    dv = v_{j+1} - v_j.
// The seabed's derivatives are exact (seabed_force_jacobian). The drag's are taken in the node
// velocity at a frozen tangent and submerged share; the mass matrix is frozen at the current
// tangent; the top segment's unstretched length (a state of the winch) is not differentiated.
// These omissions only make Newton's matrix inexact, never the solution: the Newton iteration
// still converges to the stage equations of implicit_derivatives().
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "gear/cable_block.hpp"

namespace icesim::gear {

namespace {

core::Mat3 outer(const core::Vec3& a, const core::Vec3& b) { return a * b.transpose(); }

// d(drag force)/d(relative water velocity r) of add_drag (cable_block.cpp) at a frozen tangent t:
// f = kn rn + kt rt t, rn = (I - t t^T) r, rt = t.r, kn = s (cdn |rn| + cda |r|),
// kt = s (cdt |rt| + cda |r|).
core::Mat3 drag_jacobian(double s, double cdn, double cdt, double cda, const core::Vec3& r,
                         const core::Vec3& t) {
  const double rt = r.dot(t);
  const core::Vec3 rn = r - rt * t;
  const double rnn = rn.norm(), rr = r.norm();
  const double kn = s * (cdn * rnn + cda * rr), kt = s * (cdt * std::abs(rt) + cda * rr);
  const core::Mat3 tt = outer(t, t);
  core::Vec3 dkn = core::Vec3::Zero(), dkt = core::Vec3::Zero();
  if (rnn > 0) dkn += s * cdn * rn / rnn;
  if (rr > 0) {
    dkn += s * cda * r / rr;
    dkt += s * cda * r / rr;
  }
  dkt += s * cdt * (rt > 0 ? 1.0 : (rt < 0 ? -1.0 : 0.0)) * t;
  return kn * (core::Mat3::Identity() - tt) + kt * tt + outer(rn, dkn) + outer(rt * t, dkt);
}

}  // namespace

void CableBlock::implicit_jacobian_blocks(double t, core::ConstStateView xs) const {
  const std::size_t n = node_count();
  load_implicit_nodes(t, xs);
  const ImplicitWork& w = wi_;
  JacobianWork& j = wj_;
  if (j.ad.size() != n) throw core::RunError(name() + ": stage solver workspace size mismatch");
  const double top_len = xs[top_len_][0];
  const double top_rate = winch_rate(t, top_len);
  // Per node the force Jacobians dF/dx (k*) and dF/dv (c*) to the previous, own and next node,
  // accumulated in the a* and b* blocks, then premultiplied by the inverse mass matrix.
  for (std::size_t i = 0; i < n; ++i) {
    j.al[i].setZero(), j.ad[i].setZero(), j.au[i].setZero();
    j.bl[i].setZero(), j.bd[i].setZero(), j.bu[i].setZero();
    j.prescribed[i] = (i == 0 && p_.top_end != EndKind::kFree) ||
                      (i + 1 == n && p_.bottom_end == EndKind::kFixed);
  }
  // Segment unit vectors (for the node tangents) and the segment force Jacobians.
  std::vector<double>& qx = wi_.qx;
  std::vector<double>& qy = wi_.qy;
  std::vector<double>& qz = wi_.qz;
  for (std::size_t s = 0; s + 1 < n; ++s) {
    const double l0 = s == 0 ? top_len : seg_l0_[s];
    const core::Vec3 d(w.x[s + 1] - w.x[s], w.y[s + 1] - w.y[s], w.z[s + 1] - w.z[s]);
    const double l = d.norm();
    const core::Vec3 q = l > 0 ? core::Vec3(d / l) : core::Vec3::Zero();
    qx[s] = q.x(), qy[s] = q.y(), qz[s] = q.z();
    const double e = l / l0 - 1.0;
    if (!(e > 0.0)) continue;
    const core::Vec3 dv(w.vx[s + 1] - w.vx[s], w.vy[s + 1] - w.vy[s], w.vz[s + 1] - w.vz[s]);
    const double de = q.dot(dv) / l0 - (s == 0 ? l / (l0 * l0) * top_rate : 0.0);
    const double r = std::fmin(1.0, e / kDampingRampStrain);
    const double dr = e < kDampingRampStrain ? 1.0 / kDampingRampStrain : 0.0;
    const double c = seg_.c_int[s];
    const double tension = seg_.ea[s] * e + r * c * de;
    if (!(tension > 0.0)) continue;
    const core::Mat3 p = core::Mat3::Identity() - outer(q, q);
    core::Vec3 dt_dd = (seg_.ea[s] / l0 + c * dr * de / l0) * q + c * r * (p * dv) / (l0 * l);
    if (s == 0) dt_dd -= c * r * top_rate / (l0 * l0) * q;
    const core::Mat3 kd = outer(q, dt_dd) + (tension / l) * p;
    const core::Mat3 cd = (r * c / l0) * outer(q, q);
    // Node s carries +f, node s+1 carries -f; f depends on x_{s+1} - x_s.
    j.ad[s] -= kd, j.au[s] += kd, j.al[s + 1] += kd, j.ad[s + 1] -= kd;
    j.bd[s] -= cd, j.bu[s] += cd, j.bl[s + 1] += cd, j.bd[s + 1] -= cd;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (j.prescribed[i]) {
      j.al[i].setZero(), j.ad[i].setZero(), j.au[i].setZero();
      j.bl[i].setZero(), j.bd[i].setZero(), j.bu[i].setZero();
      continue;
    }
    const NodeProps np = cached_props(i, top_len);
    if (bed_) {
      double kx[9], kv[9];
      seabed_force_jacobian(p_.seabed, bed_z_, np.dl, w.z[i], w.vx[i], w.vy[i], w.vz[i], kx, kv);
      j.ad[i] += Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(kx);
      j.bd[i] += Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(kv);
    }
    core::Vec3 tg;  // the node's tangent, as in implicit_derivatives()
    if (i == 0) {
      tg = core::Vec3(qx[0], qy[0], qz[0]);
    } else if (i + 1 == n) {
      tg = core::Vec3(qx[n - 2], qy[n - 2], qz[n - 2]);
    } else {
      tg = core::Vec3(qx[i - 1] + qx[i], qy[i - 1] + qy[i], qz[i - 1] + qz[i]);
      const double tn = tg.norm();
      if (tn > 0) tg /= tn;
    }
    double adn = 0.0, adt = 0.0;
    if (water_) {
      const double s = submerged_share(w.eta[i] - w.z[i], np.d);
      if (s > 0.0) {
        const core::Vec3 rel(w.u[i] - w.vx[i], w.v[i] - w.vy[i], w.w[i] - w.vz[i]);
        j.bd[i] -= drag_jacobian(s, np.cdn, np.cdt, pm_cda_[i], rel, tg);  // dr/dv = -I
        adn = s * rho_ * (np.can + pm_ca_[i]);
        adt = s * rho_ * (np.cat + pm_ca_[i]);
      }
    }
    // M^{-1} = (1/alpha) (I - beta / (alpha + beta) t t^T) (Sherman-Morrison, as derivatives()),
    // applied as M^{-1} X = (X - kappa t (t^T X)) / alpha: a rank-one update, not a 3x3 product.
    const double alpha = np.m + adn, beta = adt - adn;
    const double inv_alpha = 1.0 / alpha, kappa = beta / (alpha + beta);
    for (core::Mat3* a : {&j.al[i], &j.ad[i], &j.au[i], &j.bl[i], &j.bd[i], &j.bu[i]}) {
      const Eigen::RowVector3d tx = kappa * (tg.transpose() * *a);
      *a = inv_alpha * (*a - tg * tx);
    }
  }
}

bool CableBlock::implicit_setup(double t, core::ConstStateView xs, double gamma) {
  implicit_jacobian_blocks(t, xs);
  JacobianWork& j = wj_;
  const std::size_t n = node_count();
  const double g2 = gamma * gamma;
  for (std::size_t i = 0; i < n; ++i) {
    if (j.prescribed[i]) {
      j.s.lower(i).setZero(), j.s.upper(i).setZero();
      j.s.diag(i).setIdentity();
      continue;
    }
    j.s.lower(i) = -gamma * j.bl[i] - g2 * j.al[i];
    j.s.diag(i) = core::Mat3::Identity() - gamma * j.bd[i] - g2 * j.ad[i];
    j.s.upper(i) = -gamma * j.bu[i] - g2 * j.au[i];
  }
  j.gamma = gamma;
  return j.s.factor();
}

void CableBlock::implicit_solve(core::StateView bz) const {
  const JacobianWork& j = wj_;
  const std::size_t n = node_count();
  auto b = bz[nodes_];
  if (b.size() != kStride * n || j.ad.size() != n)
    throw core::RunError(name() + ": implicit_solve without a matching implicit_setup");
  const double gamma = j.gamma;
  auto bx = [&](std::size_t i) {
    return core::Vec3(b[kStride * i], b[kStride * i + 1], b[kStride * i + 2]);
  };
  auto bv = [&](std::size_t i) {
    return core::Vec3(b[kStride * i + 3], b[kStride * i + 4], b[kStride * i + 5]);
  };
  std::vector<core::Vec3>& c = wj_.c;
  std::vector<core::Vec3>& r = wj_.r;
  const BlockTridiagonal3& f = j.s;
  for (std::size_t i = 0; i < n; ++i)
    c[i] = j.prescribed[i] ? core::Vec3(bx(i) - gamma * bv(i)) : bx(i);
  // Right-hand side and the forward sweep of the block Thomas algorithm in one pass
  // (BlockTridiagonal3::solve's operations, in its order).
  for (std::size_t i = 0; i < n; ++i) {
    if (j.prescribed[i]) {
      r[i] = bx(i);
    } else {
      core::Vec3 bc = j.bd[i] * c[i];
      if (i > 0) bc += j.bl[i] * c[i - 1];
      if (i + 1 < n) bc += j.bu[i] * c[i + 1];
      r[i] = bx(i) + gamma * (bv(i) - bc);
    }
    if (i > 0) r[i] -= f.multiplier(i) * r[i - 1];
  }
  // Backward sweep, writing each node's zx and zv = (zx - c) / gamma as soon as it is final.
  auto store = [&](std::size_t i) {
    double* q = b.data() + kStride * i;
    const core::Vec3 zv = j.prescribed[i] ? bv(i) : core::Vec3((r[i] - c[i]) / gamma);
    for (int k = 0; k < 3; ++k) q[k] = r[i][k], q[3 + k] = zv[k];
  };
  r[n - 1] = (f.pivot_inverse(n - 1) * r[n - 1]).eval();
  store(n - 1);
  for (std::size_t i = n - 1; i-- > 0;) {
    r[i] = (f.pivot_inverse(i) * (r[i] - f.upper_factor(i) * r[i + 1])).eval();
    store(i);
  }
  // The top length and hauled mass have no implicit part: identity rows, z = b.
}

std::vector<double> CableBlock::implicit_jacobian(double t, core::ConstStateView xs) const {
  implicit_jacobian_blocks(t, xs);
  const std::size_t m = state_size(), n = node_count();
  std::vector<double> jac(m * m, 0.0);
  const JacobianWork& j = wj_;
  auto put = [&](std::size_t row, std::size_t col, const core::Mat3& a) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) jac[(row + r) * m + col + c] += a(r, c);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (j.prescribed[i]) continue;
    put(position_index(i, 0), velocity_index(i, 0), core::Mat3::Identity());
    const std::size_t row = velocity_index(i, 0);
    put(row, position_index(i, 0), j.ad[i]);
    put(row, velocity_index(i, 0), j.bd[i]);
    if (i > 0)
      put(row, position_index(i - 1, 0), j.al[i]), put(row, velocity_index(i - 1, 0), j.bl[i]);
    if (i + 1 < n)
      put(row, position_index(i + 1, 0), j.au[i]), put(row, velocity_index(i + 1, 0), j.bu[i]);
  }
  return jac;
}

}  // namespace icesim::gear
