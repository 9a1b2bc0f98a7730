#include "tools/command_hydro_strip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/errors.hpp"
#include "core/triangle_mesh.hpp"
#include "hydro/body_plan.hpp"
#include "hydro/hull_mesh_from_sections.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/loading_condition_reader.hpp"
#include "hydro/strip_database.hpp"
#include "hydro/strip_theory.hpp"
#include "hydro/wamit_reader.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {
namespace {

constexpr double kPi = 3.14159265358979323846;

double parse_number(const std::string& text, const std::string& flag) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw UsageError{flag + ": expected a number, got '" + text + "'"};
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

std::vector<double> parse_headings(const std::string& text) {
  std::vector<double> out;
  for (const std::string& s : split(text, ',')) {
    const double d = parse_number(s, "--headings");
    if (d < 0.0 || d > 360.0)
      throw UsageError{"--headings: expected degrees in [0, 360], got '" + s + "'"};
    out.push_back(d * kPi / 180.0);
  }
  if (out.empty()) throw UsageError{"--headings: expected DEG,DEG,..."};
  std::vector<double> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw UsageError{"--headings: a heading is given twice in '" + text + "'"};
  return sorted;
}

std::vector<double> parse_frequencies(const std::string& text) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() != 3)
    throw UsageError{"--frequencies: expected W0:W1:N (rad/s, rad/s, count), got '" + text + "'"};
  const double w0 = parse_number(parts[0], "--frequencies");
  const double w1 = parse_number(parts[1], "--frequencies");
  const double n = parse_number(parts[2], "--frequencies");
  if (!(w0 > 0.0) || !(w1 > w0) || n < 2 || n > 1000 || n != std::floor(n))
    throw UsageError{"--frequencies: expected 0 < W0 < W1 and a whole N in [2, 1000], got '" +
                     text + "'"};
  std::vector<double> w(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < w.size(); ++i)
    w[i] = w0 + (w1 - w0) * static_cast<double>(i) / (n - 1.0);
  return w;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Undamped natural frequency of a diagonal mode: the w where w^2 (M + A(w)) = C changes sign,
// interpolated linearly between database frequencies; NaN if it is outside the range.
double natural_frequency(const hydro::HydroDatabase& db, const core::Mat6& mass, int i) {
  const double c = db.hydrostatic_stiffness(i, i);
  if (!(c > 0.0)) return std::nan("");
  double prev = 0.0;
  for (std::size_t k = 0; k < db.num_frequencies(); ++k) {
    const double w = db.omega_rad_s[k];
    const double f = w * w * (mass(i, i) + db.added_mass[k](i, i)) - c;
    if (k > 0 && prev < 0.0 && f >= 0.0) {
      const double wp = db.omega_rad_s[k - 1];
      return wp + (w - wp) * (-prev) / (f - prev);
    }
    prev = f;
  }
  return std::nan("");
}

}  // namespace

const char* hydro_strip_usage() {
  return "icesim hydro strip --sections FILE --condition FILE [--speed U] [--headings DEG,...]\n"
         "                   [--frequencies W0:W1:N] [--panels N] [--wamit ROOT] [--mesh FILE]\n"
         "                   --out FILE\n";
}

int command_hydro_strip(const std::vector<std::string>& args) {
  const Options opt(args,
                    {"--sections", "--condition", "--speed", "--headings", "--frequencies",
                     "--panels", "--wamit", "--mesh", "--out"},
                    {});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  for (const char* required : {"--sections", "--condition", "--out"})
    if (!opt.has(required)) throw UsageError{std::string("missing ") + required + " FILE"};
  const std::string sections = opt.value("--sections", "");
  const std::string condition = opt.value("--condition", "");
  const std::string out = opt.value("--out", "");
  const std::string wamit = opt.value("--wamit", "");
  const std::string mesh_path = opt.value("--mesh", "");
  if (!mesh_path.empty() && lower_extension(mesh_path) != ".stl" &&
      lower_extension(mesh_path) != ".obj")
    throw UsageError{"--mesh: expected a file ending in .stl or .obj, got '" + mesh_path + "'"};

  hydro::StripTheoryParams sp;
  sp.forward_speed_m_s = opt.number("--speed", 0.0);
  if (!(sp.forward_speed_m_s >= 0.0) || !std::isfinite(sp.forward_speed_m_s))
    throw UsageError{"--speed: expected a forward speed >= 0 m/s"};
  sp.headings_rad = parse_headings(opt.value("--headings", "0,45,90,135,152,180"));
  sp.frequencies_rad_s = parse_frequencies(opt.value("--frequencies", "0.2:3.0:30"));
  const long panels = opt.integer("--panels", 32);
  if (panels < 4 || panels > 400) throw UsageError{"--panels: expected a whole number in [4, 400]"};
  sp.frank.hull_panels = static_cast<int>(panels);

  const hydro::BodyPlan plan = hydro::load_body_plan(sections);
  const hydro::LoadingCondition load = hydro::load_loading_condition(condition);
  const hydro::StripTheoryResult r = hydro::run_strip_theory(plan, load, sp);
  hydro::StripDatabaseReport rep;
  const hydro::HydroDatabase db = hydro::strip_database(r, load, &rep);

  hydro::write_hydro_database_h5(db, out);
  if (!wamit.empty()) hydro::write_wamit(db, hydro::WamitFiles::from_root(wamit, false));
  double mesh_volume = 0.0;
  if (!mesh_path.empty()) {
    hydro::HullMeshParams mp;
    mp.origin_m = r.reference_point_m;
    const hydro::HullMesh hm = hydro::hull_mesh_from_sections(plan, load, mp);
    std::vector<core::Vec3> v(hm.vertices.begin(), hm.vertices.end());
    std::vector<core::TriangleMesh::Triangle> t;
    t.reserve(hm.triangles.size());
    for (const auto& tri : hm.triangles)
      t.push_back({static_cast<std::uint32_t>(tri[0]), static_cast<std::uint32_t>(tri[1]),
                   static_cast<std::uint32_t>(tri[2])});
    const core::TriangleMesh mesh(std::move(v), std::move(t));
    if (lower_extension(mesh_path) == ".stl") {
      core::write_stl_binary(mesh_path, mesh);
    } else {
      core::write_obj(mesh_path, mesh);
    }
    mesh_volume = hydro::mesh_volume_below(hm, 0.0, 0.0);
  }

  // Summary.
  const hydro::HullHydrostatics& hs = r.hydrostatics;
  const double rho = load.water_density_kg_m3;
  const double lpp = plan.length_m();
  const double beam = 2.0 * hs.max_half_breadth_m;
  const double gmt = hs.kb_m + hs.bmt_m - load.kg_m, gml = hs.kb_m + hs.bml_m - load.kg_m;
  std::printf("hull: %zu stations, Lpp %.3f m, B %.3f m, T %.3f m\n", plan.stations.size(), lpp,
              beam, load.draught_m);
  std::printf(
      "hydrostatics: volume %.2f m^3, displacement %.2f t (rho %.1f), Cb %.4f (Lpp B T), "
      "LCB %.3f m from AP, KB %.3f m, KM %.3f m, GM_T %.3f m, GM_L %.2f m\n",
      hs.volume_m3, rho * hs.volume_m3 / 1000.0, rho, hs.volume_m3 / (lpp * beam * load.draught_m),
      hs.lcb_m, hs.kb_m, hs.kb_m + hs.bmt_m, gmt, gml);
  std::printf(
      "mass: %.2f t, reference point (database origin) x %.3f m from AP, z %.3f m above "
      "keel (on the waterline)\n",
      r.mass_kg / 1000.0, rep.reference_point_m.x(), rep.reference_point_m.z());
  std::printf("frequencies: %zu from %.4g to %.4g rad/s; headings:", db.num_frequencies(),
              db.omega_rad_s.front(), db.omega_rad_s.back());
  for (double h : db.heading_rad) std::printf(" %.6g", h * 180.0 / kPi);
  std::printf(" deg; speed %.4g m/s\n", sp.forward_speed_m_s);
  for (auto [i, name] : {std::pair{2, "heave"}, std::pair{3, "roll"}, std::pair{4, "pitch"}}) {
    const double wn = natural_frequency(db, r.mass, i);
    if (std::isfinite(wn)) {
      std::printf("natural period %s: %.3f s (%.4f rad/s)\n", name, 2.0 * kPi / wn, wn);
    } else {
      std::printf("natural period %s: outside the frequency range\n", name);
    }
  }
  if (rep.forward_speed)
    std::printf(
        "forward speed: A, B at encounter frequency (full STF matrices, antisymmetry %.3g "
        "relative), X at wave frequency; dropped constant speed damping up to %.4g\n",
        rep.antisymmetry, rep.dropped_damping_infinite_max);
  std::printf("wrote %s\n", out.c_str());
  if (!wamit.empty())
    std::printf("wrote %s.1, %s.3, %s.hst (ULEN 1 m)\n", wamit.c_str(), wamit.c_str(),
                wamit.c_str());
  if (!mesh_path.empty())
    std::printf("wrote %s (origin at the reference point; volume below the waterline %.2f m^3)\n",
                mesh_path.c_str(), mesh_volume);
  return 0;
}

}  // namespace icesim::tools
