#pragma once
// Frank's close-fit source method (W. Frank 1967, "Oscillation of cylinders in or below the free
// surface of deep fluids", NSRDC report 2375) for the 2-D radiation problem of a section symmetric
// about its centreline: constant-strength pulsating sources on straight panels of the submerged
// half-contour, mirrored to port, with the deep-water free-surface Green function of
// green_function_2d.hpp; the normal-velocity condition is collocated at panel midpoints.
//
// Irregular frequencies (where the source representation is not unique, Frank 1967 section 5;
// John 1950) are removed by an interior lid (after Ohmatsu 1975): extra source panels on the
// waterplane inside the section with the condition dphi/dz = 0 just below them. The extended system
// has a unique solution at every frequency and the exterior potential is unchanged; see
// docs/strip_theory.md.
//
// Conventions: the y > 0 half is given (the section is symmetric), z up, waterline z = 0. Time
// factor exp(+i w t). Modes: 2 sway (y), 3 heave (z), 4 roll about the waterline centre point (y,
// z) = (0, 0), positive from +y towards +z. Coefficients per unit length: force_i = -(a_ij dv_j/dt
// + b_ij v_j).
#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace icesim::hydro {

struct FrankParams {
  int hull_panels = 32;   // panels on the submerged half contour (distributed over its segments)
  int lid_panels = -1;    // panels on the half lid; -1: half the hull panel density; 0: no lid
  int gauss_points = 6;   // Gauss-Legendre points for the regular part of G on each panel
  void validate() const;  // throws core::InputError naming frank.<key>
};

// 2-D coefficients per unit length (kg/m, kg/(m s), kg m/m, ...) about the waterline centre point.
struct SectionCoefficients2d {
  double a22 = 0, b22 = 0, a33 = 0, b33 = 0, a44 = 0, b44 = 0, a24 = 0, b24 = 0;
};

class FrankCloseFit {
 public:
  // y_m, z_m: the submerged starboard half contour, from the keel (centreline or its flat-bottom
  // corner) up to the waterline z = 0; y >= 0, z <= 0. A point on the centreline is prepended when
  // the first point has y > 0 (flat bottom); the last point must lie on z = 0.
  FrankCloseFit(const std::vector<double>& y_m, const std::vector<double>& z_m,
                FrankParams params = {});

  // Solves the heave (symmetric) and sway/roll (antisymmetric) problems at frequency omega_rad_s.
  // Keeps the radiation potentials (per unit velocity) for diffraction via potential().
  SectionCoefficients2d solve(double omega_rad_s, double rho_kg_m3, double g_m_s2);
  // The omega -> infinity limit: phi = 0 on z = 0 (G = ln r - ln r'); damping is zero.
  SectionCoefficients2d solve_infinite_frequency(double rho_kg_m3);

  int panel_count() const { return n_; }
  // Geometry of the starboard hull panels: midpoints, unit normals into the fluid, lengths.
  const Eigen::VectorXd& mid_y() const { return mid_y_; }
  const Eigen::VectorXd& mid_z() const { return mid_z_; }
  const Eigen::VectorXd& normal_y() const { return nrm_y_; }
  const Eigen::VectorXd& normal_z() const { return nrm_z_; }
  const Eigen::VectorXd& length() const { return len_; }
  // Radiation potential of mode 2, 3 or 4 at the starboard midpoints from the last solve(), per
  // unit velocity (m^2/s per m/s). On port, mode 3 is even and modes 2, 4 are odd in y.
  const Eigen::VectorXcd& potential(int mode) const;
  // Reciprocal condition number estimate of the last symmetric and antisymmetric systems.
  double last_rcond_symmetric() const { return rcond_sym_; }
  double last_rcond_antisymmetric() const { return rcond_anti_; }

 private:
  void precompute_logs();
  void assemble_regular(double nu);
  void assemble(bool infinite, int parity, int lid);
  double estimate_rcond(const Eigen::MatrixXcd& m, const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu);

  FrankParams params_;
  int n_ = 0;                          // hull panels
  int l_ = 0;                          // lid panels
  Eigen::VectorXd ya_, za_, yb_, zb_;  // panel end points (hull then lid)
  Eigen::VectorXd mid_y_, mid_z_, nrm_y_, nrm_z_, len_;
  Eigen::VectorXd gauss_x_, gauss_w_;          // on [0, 1], near panels
  Eigen::VectorXd gauss_far_x_, gauss_far_w_;  // on [0, 1], panels far from the field point
  // Frequency-independent analytic log integrals, per copy (0: the panel, 1: its port mirror):
  // value and normal derivative (hull rows: along the normal; lid rows: d/dz) of ln r and ln r'.
  Eigen::MatrixXd log_val_[2], log_dn_[2], img_val_[2], img_dn_[2];
  Eigen::MatrixXcd reg_val_[2], reg_dn_[2];  // regular + wave part at one frequency
  // Workspaces, sized once.
  Eigen::MatrixXcd system_;            // (n + l) x (n + l): condition rows
  Eigen::MatrixXcd potential_matrix_;  // n x (n + l): potential at hull midpoints
  Eigen::MatrixXcd rhs_, sigma_;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
  Eigen::VectorXcd phi2_, phi3_, phi4_;
  double rcond_sym_ = 0.0, rcond_anti_ = 0.0;
};

}  // namespace icesim::hydro
