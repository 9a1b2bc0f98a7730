// Strip theory (STF 1970), hydrostatics from sections, the hull mesh and the body-plan readers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "hydro/body_plan.hpp"
#include "hydro/frank_close_fit.hpp"
#include "hydro/hull_mesh_from_sections.hpp"
#include "hydro/lewis_form.hpp"
#include "hydro/section_hydrostatics.hpp"
#include "hydro/strip_theory.hpp"

namespace icesim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

BodyPlan box_barge(double l, double b, double d, int stations) {
  BodyPlan plan;
  for (int i = 0; i < stations; ++i) {
    Station s;
    s.x_m = l * i / (stations - 1);
    s.z_m = {0.0, d};
    s.y_m = {0.5 * b, 0.5 * b};
    plan.stations.push_back(s);
  }
  return plan;
}

// Wigley hull y = B/2 (1 - (2 xi/L)^2)(1 - (z'/T)^2), z' depth below the waterline (Journee 1992,
// TU Delft report 909); vertical sides above the waterline up to 1.5 T.
BodyPlan wigley(double l, double b, double t, int stations, int levels) {
  BodyPlan plan;
  for (int i = 0; i < stations; ++i) {
    Station s;
    s.x_m = l * i / (stations - 1);
    const double xi = 2.0 * (s.x_m - 0.5 * l) / l;
    for (int k = 0; k <= levels; ++k) {
      const double z = t * k / levels;
      const double zp = (t - z) / t;
      s.z_m.push_back(z);
      s.y_m.push_back(0.5 * b * (1.0 - xi * xi) * (1.0 - zp * zp));
    }
    s.z_m.push_back(1.5 * t);
    s.y_m.push_back(s.y_m.back());
    plan.stations.push_back(s);
  }
  return plan;
}

LoadingCondition loading(double t, double kg) {
  LoadingCondition c;
  c.draught_m = t;
  c.kg_m = kg;
  c.water_density_kg_m3 = kRho;
  c.gravity_m_s2 = kG;
  return c;
}

// Box barge L x B x T: V = L B T, KB = T/2, BM_T = B^2/(12 T), BM_L = L^2/(12 T) (Rawson &
// Tupper, ch. 4). Section areas and waterline breadths are exact; the trapezoidal rule over 41
// stations integrates x^2 with relative error 2 (h/L)^2 = 0.125 %, hence 0.2 % on C55.
TEST(StripTheory, BoxBargeHydrostatics) {
  const double l = 100.0, b = 20.0, t = 5.0, d = 10.0, kg = 6.0;
  const BodyPlan plan = box_barge(l, b, d, 41);
  const LoadingCondition load = loading(t, kg);
  const HullHydrostatics h = hull_hydrostatics(plan, load);
  const double v = l * b * t;
  EXPECT_NEAR(h.volume_m3, v, 1e-9 * v);
  EXPECT_NEAR(h.kb_m, 0.5 * t, 1e-12);
  EXPECT_NEAR(h.lcb_m, 0.5 * l, 1e-9);
  EXPECT_NEAR(h.bmt_m, b * b / (12.0 * t), 1e-9);
  EXPECT_NEAR(h.bml_m, l * l / (12.0 * t), 0.002 * l * l / (12.0 * t));

  StripTheoryParams p;
  p.frequencies_rad_s = {0.5};
  p.headings_rad = {kPi};
  p.frank.hull_panels = 8;  // restoring and mass do not depend on the radiation solution
  const StripTheoryResult r = run_strip_theory(plan, load, p);
  const double gmt = 0.5 * t + b * b / (12.0 * t) - kg, gml = 0.5 * t + l * l / (12.0 * t) - kg;
  EXPECT_NEAR(r.restoring(2, 2), kRho * kG * l * b, 1e-9 * kRho * kG * l * b);
  EXPECT_NEAR(r.restoring(3, 3), kRho * kG * v * gmt, 1e-9 * kRho * kG * v * gmt);
  EXPECT_NEAR(r.restoring(4, 4), kRho * kG * v * gml, 0.002 * kRho * kG * v * gml);
  EXPECT_NEAR(r.restoring(2, 4), 0.0, 1e-6 * kRho * kG * l * b * l);  // reference at LCF
  EXPECT_NEAR(r.mass_kg, kRho * v, 1e-6 * kRho * v);
}

// Box barge: the heave natural frequency w_n = sqrt(C33 / (m + A33(w_n))) with C33 = rho g L B and
// m = rho L B T (analytic) and A33 = L a33 of the 2-D section from the Lewis form (independent
// code, B/T = 4 and sigma = 1; the Lewis form rounds the bilge, within 10 % on a33, i.e. 3 % on
// w_n). The RAO must pass through -90 degrees of phase at the natural frequency of its own A33(w),
// and tend to 1 (heave) and to the wave slope (pitch) in long head waves.
TEST(StripTheory, BoxBargeHeaveNaturalPeriodAndLongWaveLimits) {
  const double l = 100.0, b = 20.0, t = 5.0, d = 10.0;
  const BodyPlan plan = box_barge(l, b, d, 11);
  const LoadingCondition load = loading(t, 6.0);
  const double m = kRho * l * b * t, c33 = kRho * kG * l * b;
  // Analytic estimate by fixed-point iteration on the Lewis-form added mass.
  const LewisForm lewis(0.5 * b, t, 1.0);
  double wn = std::sqrt(c33 / m);
  for (int it = 0; it < 50; ++it) wn = std::sqrt(c33 / (m + l * lewis.solve(wn, kRho, kG).a33));

  StripTheoryParams p;
  p.frequencies_rad_s = {0.15, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2};
  p.headings_rad = {kPi};
  const StripTheoryResult r = run_strip_theory(plan, load, p);
  // Natural frequency of the strip-theory model: zero of the real heave impedance.
  double w_zero = 0.0;
  for (std::size_t i = 1; i < p.frequencies_rad_s.size(); ++i) {
    auto re = [&](std::size_t j) {
      const double w = p.frequencies_rad_s[j];
      return c33 - w * w * (r.mass(2, 2) + r.added_mass[j](2, 2));
    };
    if (re(i - 1) > 0.0 && re(i) <= 0.0) {
      const double w0 = p.frequencies_rad_s[i - 1], w1 = p.frequencies_rad_s[i];
      w_zero = w0 + (w1 - w0) * re(i - 1) / (re(i - 1) - re(i));
    }
  }
  ASSERT_GT(w_zero, 0.0);
  EXPECT_NEAR(w_zero, wn, 0.03 * wn);
  RecordProperty("heave_natural_period_strip_s", std::to_string(2 * kPi / w_zero));
  RecordProperty("heave_natural_period_lewis_s", std::to_string(2 * kPi / wn));
  // Long waves (lambda = 2740 m = 27 L): |heave RAO| -> 1, pitch -> k (wave slope), phases ~ 0/90.
  const std::complex<double> x3 = r.rao[0](2, 0), x5 = r.rao[0](4, 0);
  const double k = 0.15 * 0.15 / kG;
  EXPECT_NEAR(std::abs(x3), 1.0, 0.01);
  EXPECT_NEAR(std::abs(x5) / k, 1.0, 0.03);
  // Long-wave excitation: Froude-Krylov rho g Awp e^{-kT} ~ C33 - w^2 m, plus the long-wave
  // diffraction -w^2 A33 (G. I. Taylor), so F3 -> C33 - w^2 (m + A33); the remaining error is the
  // length effect 1 - sinc(kL/2) = 0.2 % at kL = 0.23.
  const double w0 = 0.15;
  const double f_long = c33 - w0 * w0 * (m + r.added_mass[0](2, 2));
  EXPECT_NEAR(std::abs(r.excitation[0](2, 0)) / f_long, 1.0, 0.01);
}

// Constant-section barge, no transom terms: STF strip theory against the textbook forms of
// Salvesen, Tuck & Faltinsen (1970, Table 1) with the 2-D coefficients a33, b33, a22, b22 of the
// rectangle from Frank close-fit at the encounter frequency. Reference point at mid-length, so
// int xi dxi = 0 and the speed terms stand alone:
//   A33 = a33 L, B33 = b33 L; A35 = -U B33/w^2, A53 = +U B33/w^2; B35 = U A33, B53 = -U A33;
//   A55 = a33 I2 + U^2/w^2 A33, B55 = b33 I2 + U^2/w^2 B33;
//   A26 = +U B22/w^2, A62 = -U B22/w^2; B26 = -U A22, B62 = +U A22; A66 = a22 I2 + U^2/w^2 A22.
// I2 = int xi^2 dxi by the trapezoidal rule over the stations, as the strip integration does:
// exactly L^3/12 + L h^2/6 for a quadratic (trapezoid error (L h^2/12) f'').
TEST(StripTheory, BargeSpeedTermsAreTheStfTextbookForms) {
  const double l = 80.0, b = 16.0, t = 4.0, d = 8.0, u = 4.0;
  const int stations = 11;
  const BodyPlan plan = box_barge(l, b, d, stations);
  const LoadingCondition load = loading(t, 4.0);
  StripTheoryParams p;
  p.frequencies_rad_s = {0.4, 0.9, 1.5};
  p.headings_rad = {kPi};
  p.transom_terms = false;
  p.forward_speed_m_s = u;
  const StripTheoryResult r = run_strip_theory(plan, load, p);
  const double h = l / (stations - 1), i2 = l * l * l / 12.0 + l * h * h / 6.0;
  FrankCloseFit section({0.5 * b, 0.5 * b}, {-t, 0.0}, p.frank);
  for (std::size_t k = 0; k < p.frequencies_rad_s.size(); ++k) {
    const double w = p.frequencies_rad_s[k];
    const SectionCoefficients2d c = section.solve(w, kRho, kG);
    const core::Mat6& a = r.added_mass[k];
    const core::Mat6& bb = r.damping[k];
    const double a33 = c.a33 * l, b33 = c.b33 * l, a22 = c.a22 * l, b22 = c.b22 * l;
    const double q = u / (w * w);
    // Same sections, same panels: round-off only (1e-9 of the scale of each entry).
    auto near = [&](double got, double expected, double scale, const char* what) {
      EXPECT_NEAR(got, expected, 1e-9 * scale) << what << " at w = " << w;
    };
    near(a(2, 2), a33, a33, "A33");
    near(bb(2, 2), b33, b33, "B33");
    near(a(2, 4), -q * b33, a33 * l, "A35");
    near(a(4, 2), q * b33, a33 * l, "A53");
    near(bb(2, 4), u * a33, a33 * l * w, "B35");
    near(bb(4, 2), -u * a33, a33 * l * w, "B53");
    near(a(4, 4), c.a33 * i2 + u * u / (w * w) * a33, a33 * l * l, "A55");
    near(bb(4, 4), c.b33 * i2 + u * u / (w * w) * b33, b33 * l * l, "B55");
    near(a(1, 5), q * b22, a22 * l, "A26");
    near(a(5, 1), -q * b22, a22 * l, "A62");
    near(bb(1, 5), -u * a22, a22 * l * w, "B26");
    near(bb(5, 1), u * a22, a22 * l * w, "B62");
    near(a(5, 5), c.a22 * i2 + u * u / (w * w) * a22, a22 * l * l, "A66");
  }
}

// Wigley hull (L/B = 10, B/T = 1.6, C_B = 4/9). We found no published RAO table we could cite with
// confidence (Journee 1992, report 909, gives plots only), so this test checks exact properties of
// STF strip theory instead: the long-wave limits, zero-speed reciprocity, the STF forward-speed
// relations A35 - A53 = -2 U B33^0 / w^2 and B35 - B53 = 2 U A33^0 (STF 1970, Table 1, no transom),
// the hydrostatic volume (C_B L B T), and the mesh volume against the section integral.
TEST(StripTheory, WigleyHullStripTheoryProperties) {
  const double l = 100.0, b = 10.0, t = 6.25;
  const BodyPlan plan = wigley(l, b, t, 41, 16);
  LoadingCondition load = loading(t, 5.0);
  const HullHydrostatics h = hull_hydrostatics(plan, load);
  // C_B = 4/9 analytically; polygons with 16 levels and trapezoids over 41 stations: 0.5 %.
  EXPECT_NEAR(h.volume_m3 / (l * b * t), 4.0 / 9.0, 0.005 * 4.0 / 9.0);

  StripTheoryParams p;
  p.frequencies_rad_s = {0.2, 0.6, 0.9};
  p.headings_rad = {kPi, 0.75 * kPi};
  p.frank.hull_panels = 16;
  const StripTheoryResult r0 = run_strip_theory(plan, load, p);
  p.forward_speed_m_s = 0.3 * std::sqrt(kG * l);  // Fn = 0.3
  const StripTheoryResult ru = run_strip_theory(plan, load, p);
  const double u = p.forward_speed_m_s;
  for (std::size_t i = 0; i < p.frequencies_rad_s.size(); ++i) {
    const double w = p.frequencies_rad_s[i];
    const core::Mat6& a0 = r0.added_mass[i];
    const core::Mat6& b0 = r0.damping[i];
    EXPECT_NEAR(a0(2, 4), a0(4, 2), 1e-9 * std::abs(a0(2, 2)) * l);
    EXPECT_NEAR(b0(2, 4), b0(4, 2), 1e-9 * std::abs(b0(2, 2)) * l);
    EXPECT_GT(b0(2, 2), 0.0);
    EXPECT_GT(b0(4, 4), 0.0);
    EXPECT_GT(b0(1, 1), 0.0);
    const core::Mat6& au = ru.added_mass[i];
    const core::Mat6& bu = ru.damping[i];
    EXPECT_NEAR(au(2, 4) - au(4, 2), -2.0 * u * b0(2, 2) / (w * w), 1e-6 * std::abs(a0(2, 2)) * l);
    EXPECT_NEAR(bu(2, 4) - bu(4, 2), 2.0 * u * a0(2, 2), 1e-6 * std::abs(a0(2, 2)) * l * w);
    EXPECT_NEAR(au(2, 2), a0(2, 2), 1e-9 * a0(2, 2));  // no transom: heave unchanged by speed
  }
  // Long waves, head seas: heave RAO -> 1, pitch RAO -> k, with and without speed.
  const double k = 0.2 * 0.2 / kG;
  for (const StripTheoryResult* r : {&r0, &ru}) {
    EXPECT_NEAR(std::abs(r->rao[0](2, 0)), 1.0, 0.02);
    EXPECT_NEAR(std::abs(r->rao[0](4, 0)) / k, 1.0, 0.05);
  }
  // Infinite-frequency added mass below the finite-frequency heave added mass at low frequency.
  EXPECT_GT(r0.added_mass_infinite(2, 2), 0.0);
  EXPECT_LT(r0.added_mass_infinite(2, 2), r0.added_mass[0](2, 2));
  EXPECT_GT(r0.added_mass_infinite(0, 0), 0.0);

  // Mesh of the same hull: closed, outward, and its volume below the waterline matches the
  // section integral (trapezoid vs ruled surfaces between stations differ at O(h^2): 0.3 %).
  const HullMesh mesh = hull_mesh_from_sections(plan, load);
  EXPECT_GT(mesh_volume(mesh), h.volume_m3);
  EXPECT_NEAR(mesh_volume_below(mesh, t, 0.0), h.volume_m3, 0.003 * h.volume_m3);
}

TEST(StripTheory, BoxMeshVolumesAreExact) {
  const double l = 60.0, b = 12.0, t = 4.0, d = 7.0;
  const BodyPlan plan = box_barge(l, b, d, 7);
  LoadingCondition load = loading(t, 5.0);
  HullMeshParams mp;
  mp.origin_m = Eigen::Vector3d(30.0, 0.0, t);
  const HullMesh mesh = hull_mesh_from_sections(plan, load, mp);
  EXPECT_NEAR(mesh_volume(mesh), l * b * d, 1e-9 * l * b * d);
  EXPECT_NEAR(mesh_volume_below(mesh, 0.0, 0.0), l * b * t, 1e-9 * l * b * t);
  // Outward normals: every face normal points away from the hull's centre.
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d n = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    const Eigen::Vector3d c = (a + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    EXPECT_GT(n.dot(c - Eigen::Vector3d(0.0, 0.0, 0.5 * d - t)), 0.0);
  }
  // Trimmed by the stern 1 m: the plane z = t + trim (0.5 - x/L) in body-plan axes.
  load.trim_m = 1.0;
  const HullMesh m2 = hull_mesh_from_sections(plan, load);
  const HullHydrostatics h2 = hull_hydrostatics(plan, load);
  EXPECT_NEAR(mesh_volume_below(m2, t + 0.5, -1.0 / l), h2.volume_m3, 1e-9 * h2.volume_m3);
  EXPECT_NEAR(h2.volume_m3, l * b * t, 1e-9 * l * b * t);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    load_body_plan(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BodyPlan, ReadsYamlAndCsvAlike) {
  const std::string yaml = write_file("bp_ok.yaml",
                                      "lpp_m: 10\n"
                                      "stations:\n"
                                      "  - x_m: 0\n"
                                      "    offsets: [[0, 0.5], [1, 1.0], [2, 1.0]]\n"
                                      "  - x_m: 10\n"
                                      "    offsets: [[0, 0.0], [2, 0.8]]\n");
  const std::string csv = write_file(
      "bp_ok.csv", "# test\nx_m,z_m,y_m\n0,0,0.5\n0,1,1.0\n0,2,1.0\n10,0,0.0\n10,2,0.8\n");
  const BodyPlan a = load_body_plan(yaml), c = load_body_plan(csv);
  ASSERT_EQ(a.stations.size(), 2u);
  ASSERT_EQ(c.stations.size(), 2u);
  EXPECT_EQ(a.stations[0].y_m, c.stations[0].y_m);
  EXPECT_EQ(a.stations[1].z_m, c.stations[1].z_m);
  EXPECT_DOUBLE_EQ(a.stations[0].half_breadth_at(0.5), 0.75);
  EXPECT_DOUBLE_EQ(a.length_m(), 10.0);
}

TEST(BodyPlan, ErrorsNameFileLineAndWhatWasExpected) {
  const std::string y1 =
      write_file("bp_bad1.yaml", "stations:\n  - x_m: 0\n    offsets: [[0, 0.5], [1, abc]]\n");
  EXPECT_NE(error_of(y1).find("bp_bad1.yaml:3:"), std::string::npos) << error_of(y1);
  EXPECT_NE(error_of(y1).find("expected a number"), std::string::npos) << error_of(y1);
  const std::string y2 = write_file("bp_bad2.yaml", "stations: []\nbeam: 3\n");
  EXPECT_NE(error_of(y2).find("bp_bad2.yaml:2:1: beam: unknown key"), std::string::npos)
      << error_of(y2);
  const std::string c1 = write_file("bp_bad1.csv", "x_m,z_m,y_m\n0,0,1\n0,1,x\n");
  EXPECT_NE(error_of(c1).find("bp_bad1.csv:3: y_m: expected a number, got 'x'"), std::string::npos)
      << error_of(c1);
  const std::string c2 = write_file("bp_bad2.csv", "x_m,z_m,y_m\n0,0,1\n0,0,1\n");
  EXPECT_NE(error_of(c2).find("bp_bad2.csv:3: z_m: expected z strictly increasing"),
            std::string::npos)
      << error_of(c2);
  const std::string c3 = write_file("bp_bad3.csv", "x,z,y\n");
  EXPECT_NE(error_of(c3).find("bp_bad3.csv:1: expected the header 'x_m,z_m,y_m'"),
            std::string::npos)
      << error_of(c3);
}

TEST(LoadingCondition, ValidateNamesTheKey) {
  LoadingCondition c = loading(5.0, 6.0);
  EXPECT_NO_THROW(c.validate());
  c.draught_m = -1.0;
  try {
    c.validate();
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("loading.draught_m: expected a positive number, got -1"),
              std::string::npos);
  }
  // A shallow finite depth is refused by strip theory (deep-water Green function).
  c = loading(5.0, 6.0);
  c.water_depth_m = 20.0;
  StripTheoryParams p;
  p.frequencies_rad_s = {0.3};
  p.headings_rad = {kPi};
  EXPECT_THROW(run_strip_theory(box_barge(50, 10, 8, 5), c, p), core::InputError);
}

}  // namespace
}  // namespace icesim::hydro
