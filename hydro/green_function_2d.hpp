#pragma once
// The 2-D pulsating-source Green function of deep water with the linear free-surface condition
// phi_z = nu phi on z = 0 (nu = w^2/g, z up, time factor exp(+i w t), outgoing waves).
//
//   G(P;Q) = ln r - ln r' - 2 F(Y,Z) + 2 pi i exp(nu Z) cos(nu Y),        Y = y - y0, Z = z + z0
//   F(Y,Z) = PV int_0^inf exp(k Z) cos(k Y) / (k - nu) dk
//
// (Wehausen & Laitone 1960, "Surface waves", eq. 13.31 in 2-D; Frank 1967, NSRDC report 2375,
// eq. 8; Journee & Massie 2001, "Offshore Hydromechanics", section 6.4.) The principal-value
// integral has the closed form (Abramowitz & Stegun 5.1.1 continued to complex argument)
//
//   F = Re{ exp(w) (E1(w) + i pi) },   w = nu (Z + i |Y|),
//
// which this file evaluates with the series A&S 5.1.11 for |w| <= 20 and the continued fraction
// A&S 5.1.22 beyond. For boundary integration G is split as
//
//   G = ln r + ln r' - 2 S(Y,Z) + 2 pi i exp(nu Z) cos(nu Y),   S = F + ln r'   (regular at r' =
//   0),
//
// so that the two logarithms are integrated analytically over a panel and S by Gauss quadrature.
#include <complex>

namespace icesim::hydro {

// exp(w) E1(w) for complex w off the negative real axis (and its upper side on it).
std::complex<double> exp_e1(std::complex<double> w);

// The regular part S(Y,Z) = F(Y,Z) + ln sqrt(Y^2+Z^2) and its gradient, for Z <= 0.
struct RegularWavePart {
  double s = 0.0;     // S
  double s_y = 0.0;   // dS/dY
  double s_z = 0.0;   // dS/dZ
  double s_yy = 0.0;  // d2S/dY2 (for the wave dipole of the Lewis-form sway problem)
  double s_yz = 0.0;  // d2S/dYdZ
};
RegularWavePart regular_wave_part(double y, double z, double nu);

}  // namespace icesim::hydro
