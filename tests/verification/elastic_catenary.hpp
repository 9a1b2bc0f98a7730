#pragma once
// Verification problem: the static elastic catenary of a uniform line between an anchor on a
// flat, frictionless seabed and a fairlead (Irvine 1981 "Cable Structures" sec. 2.2; the same
// equations as Jonkman 2007 NREL/TP-500-41958 eqs. 2-1..2-2 with C_B = 0, and Masciola et al.
// 2013 "MAP" for the seabed case). Given the fairlead's horizontal distance X and height h above
// the anchor, unstretched length L, submerged weight per length w and axial stiffness EA, it
// solves for the fairlead's horizontal and vertical tension H and V by Newton's method.
#include <cmath>
#include <stdexcept>

namespace icesim::verification {

struct ElasticCatenary {
  double horizontal_n = 0.0;       // H, also the tension on the seabed (frictionless)
  double vertical_n = 0.0;         // V at the fairlead
  double grounded_length_m = 0.0;  // L_B, unstretched length resting on the seabed
  double touchdown_x_m = 0.0;      // horizontal distance anchor -> touchdown, stretched
  double fairlead_tension_n() const { return std::hypot(horizontal_n, vertical_n); }
};

// Residuals of the catenary equations for trial H, V.
inline void elastic_catenary_residual(double X, double h, double L, double w, double ea, double H,
                                      double V, double& rx, double& rz) {
  if (V < w * L) {  // part on the seabed: L_B = L - V/w (Irvine eq. 2.29 with seabed)
    const double lb = L - V / w;
    rx = lb + (H / w) * std::asinh(V / H) + H * L / ea - X;
    rz = (H / w) * (std::sqrt(1.0 + (V / H) * (V / H)) - 1.0) + V * V / (2.0 * ea * w) - h;
  } else {  // fully suspended (Irvine eqs. 2.27-2.28)
    const double va = V - w * L;
    rx = (H / w) * (std::asinh(V / H) - std::asinh(va / H)) + H * L / ea - X;
    rz = (H / w) * (std::sqrt(1.0 + (V / H) * (V / H)) - std::sqrt(1.0 + (va / H) * (va / H))) +
         (V * L - 0.5 * w * L * L) / ea - h;
  }
}

inline ElasticCatenary elastic_catenary(double X, double h, double L, double w, double ea) {
  // Starting guess of Peyrot & Goulois 1979 (as in Jonkman 2007 eq. 2-3).
  const double lam =
      (L * L <= X * X + h * h) ? 0.2 : std::sqrt(3.0 * ((L * L - h * h) / (X * X) - 1.0));
  double H = std::abs(w * X / (2.0 * lam));
  double V = 0.5 * w * (h / std::tanh(lam) + L);
  for (int it = 0; it < 200; ++it) {
    double rx, rz;
    elastic_catenary_residual(X, h, L, w, ea, H, V, rx, rz);
    if (std::abs(rx) < 1e-11 * L && std::abs(rz) < 1e-11 * L) break;
    const double dH = 1e-7 * H, dV = 1e-7 * std::max(V, 1.0);
    double rxh, rzh, rxv, rzv;
    elastic_catenary_residual(X, h, L, w, ea, H + dH, V, rxh, rzh);
    elastic_catenary_residual(X, h, L, w, ea, H, V + dV, rxv, rzv);
    const double a = (rxh - rx) / dH, b = (rxv - rx) / dV, c = (rzh - rz) / dH, d = (rzv - rz) / dV;
    const double det = a * d - b * c;
    double sH = -(d * rx - b * rz) / det, sV = -(-c * rx + a * rz) / det;
    // Damped step keeping H > 0.
    double f = 1.0;
    while (H + f * sH <= 0.0) f *= 0.5;
    H += f * sH;
    V += f * sV;
    if (it == 199) throw std::runtime_error("elastic_catenary: Newton did not converge");
  }
  ElasticCatenary r;
  r.horizontal_n = H;
  r.vertical_n = V;
  r.grounded_length_m = std::max(0.0, L - V / w);
  r.touchdown_x_m = r.grounded_length_m * (1.0 + H / ea);  // grounded part stretched by H/EA
  return r;
}

}  // namespace icesim::verification
