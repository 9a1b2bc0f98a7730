#pragma once
// Lewis forms (F. M. Lewis 1929, "The inertia of the water surrounding a vibrating ship", SNAME
// Trans. 37) and their 2-D heave and sway added mass and damping by the multipole method of Ursell
// (1949, "On the heaving motion of a circular cylinder on the surface of a fluid", QJMAM 2) as
// extended to Lewis forms by Tasai (1959, Rep. Res. Inst. Appl. Mech. Kyushu Univ. 7) and
// Porter (1960); see Journee & Massie 2001, "Offshore Hydromechanics", section 6.3.
//
// The mapping  y + i z = M (zeta + a1/zeta + a3/zeta^3)  takes the lower half of the outside of the
// unit circle onto the fluid below z = 0; the unit circle becomes the section contour.
//
// Validity: the mapping must be one-to-one outside the unit circle, i.e. dw/dzeta = 0 only for
// |zeta| < 1, and the half contour must not cross the centreline. lewis_coefficients() checks both
// and throws core::InputError outside that range; in terms of H0 = b/T it is about (3 pi/32)(2 -
// 1/H0) < sigma < (pi/32)(10 + H0 + 1/H0) for H0 >= 1 (Journee 1992, "Strip theory algorithms", TU
// Delft report 912, section 3). Sections with a bulb, a hollow bottom or re-entrant corners are
// beyond Lewis forms: use FrankCloseFit.
#include <vector>

#include "hydro/frank_close_fit.hpp"

namespace icesim::hydro {

struct LewisCoefficients {
  double a1 = 0.0;
  double a3 = 0.0;
  double scale_m = 0.0;  // M
};

// From the half-breadth b and draught T at the waterline and the area coefficient
// sigma = A / (2 b T) (Journee & Massie 2001, eqs. 6.x: C1, a3, a1, M).
LewisCoefficients lewis_coefficients(double half_breadth_m, double draught_m,
                                     double area_coefficient);

// Points of the starboard half contour from keel (theta = -pi/2) to waterline (theta = 0).
void lewis_contour(const LewisCoefficients& c, int points, std::vector<double>& y_m,
                   std::vector<double>& z_m);

struct LewisParams {
  int multipoles = 12;    // terms of the multipole series per parity
  int collocation = 120;  // points on the quarter circle (least squares)
  void validate() const;  // throws core::InputError naming lewis.<key>
};

class LewisForm {
 public:
  LewisForm(double half_breadth_m, double draught_m, double area_coefficient, LewisParams p = {});
  // Heave (a33, b33) and sway (a22, b22) per unit length at omega_rad_s; roll terms are left zero.
  SectionCoefficients2d solve(double omega_rad_s, double rho_kg_m3, double g_m_s2) const;
  const LewisCoefficients& coefficients() const { return c_; }

 private:
  LewisCoefficients c_;
  LewisParams p_;
};

}  // namespace icesim::hydro
