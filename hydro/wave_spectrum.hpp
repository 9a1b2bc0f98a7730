#pragma once
// Wave spectra per DNV-RP-C205 section 3.5.5: JONSWAP and Pierson-Moskowitz (JONSWAP, gamma = 1).
// The user gives Hs and exactly one of Tp, Tz or T1; Tz and T1 are converted to Tp with the DNV
// period relations (REFERENCES.md section 2).
#include <string>

namespace icesim::hydro {

enum class SpectrumKind { jonswap, pierson_moskowitz };
enum class PeriodKind { peak, zero_crossing, mean };  // Tp, Tz, T1 (waves.tp, waves.tz, waves.t1)

struct WaveSpectrumParams {
  SpectrumKind kind = SpectrumKind::jonswap;
  double hs_m = 2.0;  // significant wave height Hs = 4 sqrt(m0)
  PeriodKind period_kind = PeriodKind::peak;
  double period_s = 10.0;  // the value of Tp, Tz or T1, whichever period_kind says
  double gamma = 3.3;      // peak enhancement; ignored (forced 1) for PM
  // DNV's A_gamma = 1 - 0.287 ln gamma is a fit: int S = Hs^2/16 only to +0.3 % .. -1.8 % for
  // gamma in [1, 7] (-1.75 % at gamma = 7). true rescales the spectrum so that m0 = Hs^2/16.
  bool normalise_hs = false;  // waves.normalise_hs

  // Throws core::InputError naming the key (waves.hs, waves.tp|tz|t1, waves.gamma).
  void validate() const;
};

// Period ratios Tz/Tp and T1/Tp, DNV-RP-C205 sec. 3.5.5 (polynomial fits for 1 <= gamma <= 7).
double tz_over_tp(double gamma);
double t1_over_tp(double gamma);

class WaveSpectrum {
 public:
  explicit WaveSpectrum(const WaveSpectrumParams& p);  // validates p

  // One-sided spectral density S(omega) in m^2 s/rad; zero for omega <= 0.
  double density(double omega_rad_s) const;

  // Spectral moment m_n = int_0^inf omega^n S(omega) d omega (units m^2 (rad/s)^n), for n < 4
  // (m_4 diverges for the omega^-5 tail). Composite Gauss-Legendre on [0.3, 10] omega_p plus the
  // exact tail beyond 10 omega_p (the peak enhancement is 1 there to double precision); below
  // 0.3 omega_p the density is below exp(-154) of its peak.
  double moment(int n) const;
  // int_{omega_lo}^{omega_hi} omega^n S(omega) d omega by composite Gauss-Legendre.
  double band_moment(int n, double omega_lo_rad_s, double omega_hi_rad_s) const;

  double peak_frequency_rad_s() const { return omega_p_; }
  double peak_period_s() const;
  double significant_wave_height_m() const { return hs_; }
  double gamma() const { return gamma_; }
  // Periods from the moments: Tz = 2 pi sqrt(m0/m2), T1 = 2 pi m0/m1 (DNV-RP-C205 sec. 3.5.5).
  double zero_crossing_period_s() const;
  double mean_period_s() const;

 private:
  double hs_;
  double gamma_;
  double omega_p_;
  double norm_;  // A_gamma (1 for PM), times the optional renormalisation to Hs
};

}  // namespace icesim::hydro
