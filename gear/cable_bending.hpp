#pragma once
// Bending stiffness of the lumped-mass cable: an angular spring at every interior node i between
// its segments a = x_i - x_{i-1} and b = x_{i+1} - x_i,
//   E_i = k_i (1 - cos theta_i),   cos theta_i = a.b / (|a| |b|),   k_i = EI_i / lbar_i,
// with lbar_i the mean of the two unstretched neighbour lengths. Its small-angle limit
// EI theta^2 / (2 lbar) is the bending energy of the discrete elastic rod (Bergou, Wardetzky,
// Robinson, Audoly & Grinspun 2008, "Discrete elastic rods", ACM TOG 27(3), sec. 4.2:
// E = sum EI (kappa b_i)^2 / lbar_i with |kappa b| = 2 tan(theta/2) and lbar the sum of the two
// lengths), i.e. the integral of EI kappa^2 / 2 over the node's tributary length lbar_i with
// kappa = theta / lbar_i. The (1 - cos) form keeps forces bounded at any angle. The end nodes
// carry no spring: pinned and free ends take no bending moment.
#include <span>

namespace icesim::gear {

// k_i of a node joining segments of unstretched lengths la, lb and stiffnesses EIa, EIb (N m^2):
// the two half-segments bend in series, theta = M (la / (2 EIa) + lb / (2 EIb)), so
//   k = 2 / (la / EIa + lb / EIb)   (the length-weighted harmonic mean of EI over lbar),
// which is EI / l on a uniform line and 0 where either side has EI = 0 (a rope hinges a pot).
double bending_node_stiffness(double la, double lb, double ei_a, double ei_b);

// Adds the forces -grad E_i of every interior node with k[i] > 0 to f (the three forces of a
// node sum to zero) and returns sum E_i (J). x, y, z, f*: per node (n); k: per node, the ends
// ignored. Allocation-free; nodes that coincide with a neighbour are skipped (no direction).
double add_bending_forces(std::span<const double> x, std::span<const double> y,
                          std::span<const double> z, std::span<const double> k,
                          std::span<double> fx, std::span<double> fy, std::span<double> fz);

}  // namespace icesim::gear
