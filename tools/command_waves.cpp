// icesim waves --spectrum jonswap|pm --hs H (--tp T | --tz T | --t1 T) [--gamma G] [--duration S]
//              [--dt S] [--seed N] [--depth H] [--components N] [--out FILE]
// Writes the wave elevation at the origin (HDF5 /time and /waves/elevation, or CSV time,elevation)
// and prints the Hs and Tp estimated from what it wrote.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/recorder.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/spectral_estimate.hpp"
#include "hydro/time_series_synthesis.hpp"
#include "hydro/wave_realisation.hpp"
#include "tools/cli.hpp"
#include "tools/options.hpp"

namespace icesim::tools {

namespace {

void write_csv(const std::string& path, double dt, const std::vector<double>& eta) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) throw core::RunError("cannot write " + tmp);
    out << "time,elevation\n";
    out.precision(10);
    for (std::size_t i = 0; i < eta.size(); ++i)
      out << static_cast<double>(i) * dt << ',' << eta[i] << '\n';
    if (!out) throw core::RunError("writing " + tmp + " failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

int command_waves(const std::vector<std::string>& args) {
  Options opt(args,
              {"--spectrum", "--hs", "--tp", "--tz", "--t1", "--gamma", "--duration", "--dt",
               "--seed", "--depth", "--components", "--out"},
              {});
  if (!opt.positional().empty())
    throw UsageError{"unexpected argument '" + opt.positional()[0] + "'"};
  hydro::WaveSpectrumParams sp;
  const std::string kind = opt.value("--spectrum", "jonswap");
  if (kind == "jonswap") {
    sp.kind = hydro::SpectrumKind::jonswap;
  } else if (kind == "pm") {
    sp.kind = hydro::SpectrumKind::pierson_moskowitz;
  } else {
    throw UsageError{"--spectrum: expected jonswap or pm, got '" + kind + "'"};
  }
  sp.hs_m = opt.required_number("--hs");
  const int periods = opt.has("--tp") + opt.has("--tz") + opt.has("--t1");
  if (periods != 1) throw UsageError{"give exactly one of --tp, --tz, --t1"};
  if (opt.has("--tp")) {
    sp.period_kind = hydro::PeriodKind::peak;
    sp.period_s = opt.number("--tp", 0);
  } else if (opt.has("--tz")) {
    sp.period_kind = hydro::PeriodKind::zero_crossing;
    sp.period_s = opt.number("--tz", 0);
  } else {
    sp.period_kind = hydro::PeriodKind::mean;
    sp.period_s = opt.number("--t1", 0);
  }
  sp.gamma = sp.kind == hydro::SpectrumKind::jonswap ? opt.number("--gamma", 3.3) : 1.0;
  const double duration = opt.number("--duration", 1200.0);
  const double dt = opt.number("--dt", 0.1);
  if (!(duration > 0)) throw UsageError{"--duration: expected a positive number of seconds"};
  if (!(dt > 0) || dt > duration)
    throw UsageError{"--dt: expected a positive step below --duration"};
  const long seed = opt.integer("--seed", 1);
  if (seed < 0) throw UsageError{"--seed: expected a whole number >= 0"};
  hydro::SeaEnvironment env;
  env.depth_m = opt.number("--depth", std::numeric_limits<double>::infinity());
  hydro::RealisationParams rp;
  rp.components = static_cast<std::size_t>(opt.integer("--components", 200));
  rp.seed = static_cast<std::uint64_t>(seed);
  rp.duration_s = duration;
  const std::string out = opt.value("--out", "waves.h5");
  try {
    sp.validate();
    rp.validate();
    env.validate();
  } catch (const core::InputError& e) {
    throw UsageError{e.what()};
  }

  const hydro::WaveSpectrum spectrum(sp);
  const hydro::WaveComponents comps =
      hydro::make_realisation(spectrum, rp, env.depth_m, env.gravity_m_s2);
  const auto n = static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1;
  // FFT synthesis when its grid is the requested one; the direct sum of cosines otherwise.
  std::vector<double> eta;
  const hydro::ElevationSeries fft = hydro::synthesise_elevation(comps, 0.0, 0.0, 0.0, dt);
  if (std::abs(fft.dt_s - dt) <= 1e-12 * dt && fft.eta_m.size() >= n) {
    eta.assign(fft.eta_m.begin(), fft.eta_m.begin() + static_cast<long>(n));
  } else {
    eta = hydro::direct_elevation(comps, 0.0, 0.0, 0.0, dt, n);
  }
  const double hs = hydro::hs_from_series(eta);
  const std::size_t segment = std::min<std::size_t>(
      eta.size(), std::max<std::size_t>(
                      64, static_cast<std::size_t>(std::pow(
                              2.0, std::floor(std::log2(static_cast<double>(eta.size()) / 8.0))))));
  const double tp = hydro::welch_psd(eta, dt, segment).tp_s();

  if (out.size() > 4 && out.substr(out.size() - 4) == ".csv") {
    write_csv(out, dt, eta);
  } else {
    core::System empty;
    empty.finalize();
    core::RunMetadata meta;
    meta.icesim_version = version_string();
    meta.git_hash = git_hash();
    meta.command_line = "icesim waves " + opt.joined();
    meta.seed = rp.seed;
    std::ostringstream spec;
    spec << "spectrum: " << kind << "\nhs: " << sp.hs_m << "\nperiod: " << sp.period_s
         << "\ngamma: " << sp.gamma << "\ncomponents: " << rp.components
         << "\nduration: " << duration << "\ndt: " << dt << "\n";
    meta.resolved_scenario = spec.str();
    core::Recorder rec(out, empty, meta);
    for (std::size_t i = 0; i < n; ++i) rec.sample(static_cast<double>(i) * dt, empty, {});
    rec.write_array("/waves/elevation", eta, {eta.size()}, "m");
    rec.finish(0.0);
  }
  std::printf("wrote %zu samples (dt %.6g s) to %s\n", eta.size(), dt, out.c_str());
  std::printf("target:    Hs %.4f m, Tp %.4f s\n", sp.hs_m, spectrum.peak_period_s());
  std::printf("estimated: Hs %.4f m (4 sqrt(m0)), Tp %.4f s (Welch, %zu-sample segments)\n", hs, tp,
              segment);
  return 0;
}

}  // namespace icesim::tools
