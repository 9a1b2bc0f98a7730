#include "tools/command_hydro_fit.hpp"

#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "hydro/hydro_database_h5.hpp"
#include "hydro/radiation_fit.hpp"
#include "hydro/wamit_reader.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

int command_hydro_fit(const std::vector<std::string>& args) {
  Options opt(args,
              {"--wamit", "--database", "--out", "--max-order", "--tolerance", "--rho", "--ulen"},
              {});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  if (opt.has("--wamit") == opt.has("--database"))
    throw UsageError{"give exactly one of --wamit ROOT and --database FILE"};
  const long max_order = opt.integer("--max-order", 12);
  if (max_order < 2 || max_order > 40)
    throw UsageError{"--max-order: expected a whole number from 2 to 40"};
  const double tolerance = opt.number("--tolerance", 0.02);
  if (!(tolerance > 0 && tolerance < 1))
    throw UsageError{"--tolerance: expected a number in (0, 1)"};

  hydro::HydroDatabase db;
  std::filesystem::path input;
  if (opt.has("--wamit")) {
    input = opt.value("--wamit", "");
    hydro::WamitOptions w;
    w.rho_kg_m3 = opt.number("--rho", w.rho_kg_m3);
    w.length_scale_m = opt.number("--ulen", w.length_scale_m);
    if (!(w.rho_kg_m3 > 0)) throw UsageError{"--rho: expected a positive density in kg/m3"};
    if (!(w.length_scale_m > 0)) throw UsageError{"--ulen: expected a positive length in m"};
    db = hydro::read_wamit(hydro::WamitFiles::from_root(input, true), w);
  } else {
    if (opt.has("--rho") || opt.has("--ulen"))
      throw UsageError{"--rho and --ulen apply to --wamit only"};
    input = opt.value("--database", "");
    db = hydro::read_hydro_database_h5(input);
  }
  std::filesystem::path out = opt.value("--out", "");
  if (out.empty()) {
    out = input;
    out.replace_extension();
    out += "_fitted.h5";
  }

  hydro::RadiationFitOptions fit;
  fit.max_order = static_cast<int>(max_order);
  fit.min_order = std::min(fit.min_order, fit.max_order);
  fit.tolerance = tolerance;
  const bool had_inf = db.has_added_mass_inf;
  const std::vector<hydro::RadiationPairModel> models = hydro::fit_radiation_models(db, fit);
  std::printf("radiation fit of %s: %zu frequencies, tolerance %.3g, max order %ld\n",
              input.string().c_str(), db.num_frequencies(), tolerance, max_order);
  if (!had_inf) std::printf("A(inf) estimated from A(w) and K(t) (Ogilvie's relation)\n");
  std::printf("pair  order  fit_error\n");
  int n = 0;
  for (const auto& m : models) {
    if (m.velocity_dof < m.force_dof) continue;  // (j, i) is a copy of (i, j)
    std::printf("%d,%d  %5d  %.4f\n", m.force_dof + 1, m.velocity_dof + 1, m.order(), m.fit_error);
    ++n;
  }
  if (n == 0) std::printf("no DOF pair has non-zero damping: nothing to fit\n");
  hydro::write_hydro_database_h5(db, out);
  std::printf("wrote %s\n", out.string().c_str());
  return 0;
}

}  // namespace icesim::tools
