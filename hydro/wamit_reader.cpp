#include "hydro/wamit_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/errors.hpp"

namespace icesim::hydro {

namespace {

constexpr double kPi = std::numbers::pi;

// Exponent k of the length scale for a DOF pair (WAMIT User Manual, nondimensional output):
// translation- translation k0, coupled k0 + 1, rotation-rotation k0 + 2.
int length_power(int i, int j, int k0) { return k0 + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0); }

struct Row {
  std::vector<std::string> tokens;
  std::size_t line = 0;
};

class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& path) : path_(path), in_(path) {
    if (!in_) throw core::InputError(path_.string() + ": cannot open the file for reading");
  }
  // Next non-blank, non-comment row; false at the end of the file.
  bool next(Row& row) {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_;
      std::istringstream s(text);
      row.tokens.clear();
      std::string t;
      while (s >> t) row.tokens.push_back(t);
      if (row.tokens.empty() || row.tokens[0][0] == '#' || row.tokens[0][0] == '%') continue;
      row.line = line_;
      return true;
    }
    if (in_.bad()) throw core::InputError(path_.string() + ": read error");
    return false;
  }
  std::string where(const Row& row) const {
    return path_.string() + ":" + std::to_string(row.line) + ": ";
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::size_t line_ = 0;
};

double parse_number(const LineReader& r, const Row& row, std::size_t col, const char* name) {
  std::string t = row.tokens[col];
  std::replace(t.begin(), t.end(), 'D', 'E');  // Fortran double-precision exponents
  std::replace(t.begin(), t.end(), 'd', 'e');
  double v = 0.0;
  const char* first = t.data();
  if (!t.empty() && t[0] == '+') ++first;
  const auto res = std::from_chars(first, t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(v)) {
    throw core::InputError(r.where(row) + "column " + std::to_string(col + 1) + " (" + name +
                           "): expected a finite number, got '" + row.tokens[col] + "'");
  }
  return v;
}

int parse_dof(const LineReader& r, const Row& row, std::size_t col, const char* name) {
  const double v = parse_number(r, row, col, name);
  if (v != std::floor(v) || v < 1.0 || v > 6.0) {
    throw core::InputError(r.where(row) + "column " + std::to_string(col + 1) + " (" + name +
                           "): expected a DOF index 1..6, got '" + row.tokens[col] +
                           "' (generalized modes are not supported)");
  }
  return static_cast<int>(v) - 1;
}

void expect_columns(const LineReader& r, const Row& row, std::size_t lo, std::size_t hi,
                    const char* layout) {
  if (row.tokens.size() < lo || row.tokens.size() > hi) {
    std::string n = std::to_string(lo) + (hi != lo ? " or " + std::to_string(hi) : "");
    throw core::InputError(r.where(row) + "expected " + n + " columns (" + layout + "), got " +
                           std::to_string(row.tokens.size()));
  }
}

double omega_of(double first, WamitFirstColumn mode) {
  switch (mode) {
    case WamitFirstColumn::period_s:
      return 2.0 * kPi / first;  // w = 2 pi / T
    case WamitFirstColumn::angular_frequency_rad_s:
      return first;
    case WamitFirstColumn::frequency_hz:
      return 2.0 * kPi * first;  // w = 2 pi f
  }
  return first;
}

double first_of(double omega, WamitFirstColumn mode) {
  switch (mode) {
    case WamitFirstColumn::period_s:
      return 2.0 * kPi / omega;
    case WamitFirstColumn::angular_frequency_rad_s:
      return omega;
    case WamitFirstColumn::frequency_hz:
      return omega / (2.0 * kPi);
  }
  return omega;
}

const char* first_name(WamitFirstColumn mode) {
  switch (mode) {
    case WamitFirstColumn::period_s:
      return "PER (period, s)";
    case WamitFirstColumn::angular_frequency_rad_s:
      return "PER (frequency, rad/s)";
    case WamitFirstColumn::frequency_hz:
      return "PER (frequency, Hz)";
  }
  return "PER";
}

struct Entry6 {
  core::Mat6 a = core::Mat6::Zero();
  core::Mat6 b = core::Mat6::Zero();
  std::array<bool, 36> seen{};
};

void mark(const LineReader& r, const Row& row, std::array<bool, 36>& seen, int i, int j) {
  if (seen[static_cast<std::size_t>(i * 6 + j)]) {
    throw core::InputError(r.where(row) + "duplicate entry for PER " + row.tokens[0] + ", DOFs (" +
                           std::to_string(i + 1) + "," + std::to_string(j + 1) + ")");
  }
  seen[static_cast<std::size_t>(i * 6 + j)] = true;
}

void read_dot1(const std::filesystem::path& path, const WamitOptions& o, HydroDatabase& db) {
  LineReader reader(path);
  std::map<double, Entry6> freq;  // keyed by w
  Entry6 zero, inf;
  bool any_zero = false, any_inf = false;
  Row row;
  while (reader.next(row)) {
    if (row.tokens.size() < 4 || row.tokens.size() > 5) {
      expect_columns(reader, row, 5, 5, "PER I J Abar Bbar");
    }
    const double per = parse_number(reader, row, 0, first_name(o.first_column));
    const int i = parse_dof(reader, row, 1, "I");
    const int j = parse_dof(reader, row, 2, "J");
    const double abar = parse_number(reader, row, 3, "Abar");
    const double rho_lk = o.rho_kg_m3 * std::pow(o.length_scale_m, length_power(i, j, 3));
    if (per == -1.0 || per == 0.0) {
      // A(0) (PER = -1) and A(inf) (PER = 0) have no damping column.
      if (row.tokens.size() == 5) parse_number(reader, row, 4, "Bbar");
      Entry6& e = per == -1.0 ? zero : inf;
      (per == -1.0 ? any_zero : any_inf) = true;
      mark(reader, row, e.seen, i, j);
      e.a(i, j) = abar * rho_lk;  // A = Abar rho L^k
      continue;
    }
    expect_columns(reader, row, 5, 5, "PER I J Abar Bbar");
    if (!(per > 0.0)) {
      throw core::InputError(reader.where(row) + "column 1 (" + first_name(o.first_column) +
                             "): expected a positive number, -1 (w = 0) or 0 (w = inf), got '" +
                             row.tokens[0] + "'");
    }
    const double bbar = parse_number(reader, row, 4, "Bbar");
    const double w = omega_of(per, o.first_column);
    Entry6& e = freq[w];
    mark(reader, row, e.seen, i, j);
    e.a(i, j) = abar * rho_lk;      // A = Abar rho L^k
    e.b(i, j) = bbar * rho_lk * w;  // B = Bbar rho w L^k
  }
  if (freq.empty()) {
    throw core::InputError(path.string() + ": no rows at a finite, non-zero frequency");
  }
  for (auto& [w, e] : freq) {
    db.omega_rad_s.push_back(w);
    db.added_mass.push_back(e.a);
    db.radiation_damping.push_back(e.b);
  }
  db.has_added_mass_zero = any_zero;
  db.added_mass_zero = zero.a;
  db.has_added_mass_inf = any_inf;
  db.added_mass_inf = inf.a;
}

void read_dot3(const std::filesystem::path& path, const WamitOptions& o, HydroDatabase& db) {
  struct Value {
    std::size_t iw;
    double beta_deg;
    int dof;
    std::complex<double> x;
    std::size_t line;
  };
  LineReader reader(path);
  std::vector<Value> values;
  std::vector<double> betas;
  Row row;
  while (reader.next(row)) {
    expect_columns(reader, row, 7, 7, "PER BETA I |X| phase Re Im");
    const double per = parse_number(reader, row, 0, first_name(o.first_column));
    const double beta = parse_number(reader, row, 1, "BETA");
    const int i = parse_dof(reader, row, 2, "I");
    parse_number(reader, row, 3, "|X|");
    parse_number(reader, row, 4, "phase");
    const double re = parse_number(reader, row, 5, "Re");
    const double im = parse_number(reader, row, 6, "Im");
    if (per == -1.0 || per == 0.0) continue;  // the limits carry no excitation: skipped
    if (!(per > 0.0)) {
      throw core::InputError(reader.where(row) + "column 1: expected a positive number, got '" +
                             row.tokens[0] + "'");
    }
    const double w = omega_of(per, o.first_column);
    const auto it = std::find_if(db.omega_rad_s.begin(), db.omega_rad_s.end(),
                                 [&](double x) { return std::abs(x - w) <= 1e-9 * x; });
    if (it == db.omega_rad_s.end()) {
      throw core::InputError(reader.where(row) + "PER " + row.tokens[0] +
                             " is not among the frequencies of the added-mass file");
    }
    const double scale = o.rho_kg_m3 * o.g_m_s2 * std::pow(o.length_scale_m, i < 3 ? 2 : 3);
    // X = Xbar rho g L^m, m = 2 forces, 3 moments (per unit wave amplitude)
    values.push_back({static_cast<std::size_t>(it - db.omega_rad_s.begin()), beta, i,
                      std::complex<double>(re, im) * scale, row.line});
    if (std::find(betas.begin(), betas.end(), beta) == betas.end()) betas.push_back(beta);
  }
  std::sort(betas.begin(), betas.end());
  std::vector<double> headings;
  for (double b : betas) headings.push_back(b * kPi / 180.0);
  db.set_headings(headings);
  std::vector<std::array<bool, 6>> seen(db.num_frequencies() * betas.size(), std::array<bool, 6>{});
  for (const auto& v : values) {
    const std::size_t ib = static_cast<std::size_t>(
        std::lower_bound(betas.begin(), betas.end(), v.beta_deg) - betas.begin());
    auto& s = seen[v.iw * betas.size() + ib][static_cast<std::size_t>(v.dof)];
    if (s) {
      throw core::InputError(path.string() + ":" + std::to_string(v.line) +
                             ": duplicate entry for this PER, BETA and I");
    }
    s = true;
    db.excitation_at(v.dof, v.iw, ib) = v.x;
  }
  if (values.empty()) return;
  for (std::size_t iw = 0; iw < db.num_frequencies(); ++iw) {
    for (std::size_t ib = 0; ib < betas.size(); ++ib) {
      const auto& s = seen[iw * betas.size() + ib];
      if (std::none_of(s.begin(), s.end(), [](bool x) { return x; })) {
        std::ostringstream m;
        m << path.string() << ": no rows for heading " << betas[ib]
          << " deg at w = " << db.omega_rad_s[iw] << " rad/s (every heading needs every frequency)";
        throw core::InputError(m.str());
      }
    }
  }
}

void read_hst(const std::filesystem::path& path, const WamitOptions& o, HydroDatabase& db) {
  LineReader reader(path);
  Row row;
  std::array<bool, 36> seen{};
  while (reader.next(row)) {
    expect_columns(reader, row, 3, 3, "I J Cbar");
    const int i = parse_dof(reader, row, 0, "I");
    const int j = parse_dof(reader, row, 1, "J");
    const double cbar = parse_number(reader, row, 2, "Cbar");
    if (seen[static_cast<std::size_t>(i * 6 + j)]) {
      throw core::InputError(reader.where(row) + "duplicate entry for DOFs (" +
                             std::to_string(i + 1) + "," + std::to_string(j + 1) + ")");
    }
    seen[static_cast<std::size_t>(i * 6 + j)] = true;
    // C = Cbar rho g L^k, k = 2, 3, 4
    db.hydrostatic_stiffness(i, j) =
        cbar * o.rho_kg_m3 * o.g_m_s2 * std::pow(o.length_scale_m, length_power(i, j, 2));
  }
  db.has_hydrostatic_stiffness = true;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "% .16e", v);
  return buf;
}

std::ofstream open_out(const std::filesystem::path& p) {
  std::ofstream out(p);
  if (!out) throw core::RunError(p.string() + ": cannot open the file for writing");
  return out;
}

void close_out(std::ofstream& out, const std::filesystem::path& p) {
  out.close();
  if (!out) throw core::RunError(p.string() + ": write failed");
}

}  // namespace

void WamitOptions::validate() const {
  auto positive = [](double v, const char* key) {
    if (!(v > 0.0)) {
      throw core::InputError(std::string("wamit.") + key + ": expected a positive number, got " +
                             std::to_string(v));
    }
  };
  positive(rho_kg_m3, "rho");
  positive(g_m_s2, "g");
  positive(length_scale_m, "length_scale_m");
  positive(water_depth_m, "water_depth_m");
  if (!std::isfinite(rho_kg_m3) || !std::isfinite(g_m_s2) || !std::isfinite(length_scale_m)) {
    throw core::InputError("wamit: rho, g and length_scale_m must be finite");
  }
}

WamitFiles WamitFiles::from_root(const std::filesystem::path& root, bool only_existing) {
  WamitFiles f;
  const std::string r = root.string();
  f.added_mass_damping = r + ".1";
  f.excitation = r + ".3";
  f.hydrostatics = r + ".hst";
  if (only_existing) {
    if (!std::filesystem::exists(f.excitation)) f.excitation.clear();
    if (!std::filesystem::exists(f.hydrostatics)) f.hydrostatics.clear();
  }
  return f;
}

HydroDatabase read_wamit(const WamitFiles& files, const WamitOptions& options) {
  options.validate();
  if (files.added_mass_damping.empty()) {
    throw core::InputError("wamit: the added-mass and damping file (ROOT.1) is required");
  }
  HydroDatabase db;
  db.rho_kg_m3 = options.rho_kg_m3;
  db.g_m_s2 = options.g_m_s2;
  db.length_scale_m = options.length_scale_m;
  db.water_depth_m = options.water_depth_m;
  read_dot1(files.added_mass_damping, options, db);
  db.set_headings({});
  if (!files.excitation.empty()) read_dot3(files.excitation, options, db);
  if (!files.hydrostatics.empty()) read_hst(files.hydrostatics, options, db);
  db.validate("wamit " + files.added_mass_damping.string());
  return db;
}

void write_wamit(const HydroDatabase& db, const WamitFiles& files, WamitFirstColumn first_column) {
  db.validate();
  const double rho = db.rho_kg_m3;
  const double g = db.g_m_s2;
  const double len = db.length_scale_m;
  if (!files.added_mass_damping.empty()) {
    std::ofstream out = open_out(files.added_mass_damping);
    auto limit = [&](double per, const core::Mat6& a) {
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
          if (a(i, j) == 0.0) continue;
          out << fmt(per) << ' ' << i + 1 << ' ' << j + 1 << ' '
              << fmt(a(i, j) / (rho * std::pow(len, length_power(i, j, 3)))) << '\n';
        }
      }
    };
    if (db.has_added_mass_zero) limit(-1.0, db.added_mass_zero);
    if (db.has_added_mass_inf) limit(0.0, db.added_mass_inf);
    for (std::size_t k = db.num_frequencies(); k-- > 0;) {  // ascending period
      const double w = db.omega_rad_s[k];
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
          const double a = db.added_mass[k](i, j);
          const double b = db.radiation_damping[k](i, j);
          if (a == 0.0 && b == 0.0) continue;
          const double rho_lk = rho * std::pow(len, length_power(i, j, 3));
          out << fmt(first_of(w, first_column)) << ' ' << i + 1 << ' ' << j + 1 << ' '
              << fmt(a / rho_lk) << ' ' << fmt(b / (rho_lk * w)) << '\n';
        }
      }
    }
    close_out(out, files.added_mass_damping);
  }
  if (!files.excitation.empty()) {
    std::ofstream out = open_out(files.excitation);
    for (std::size_t k = db.num_frequencies(); k-- > 0;) {
      for (std::size_t ib = 0; ib < db.num_headings(); ++ib) {
        for (int i = 0; i < 6; ++i) {
          const std::complex<double> x =
              db.excitation_at(i, k, ib) / (rho * g * std::pow(len, i < 3 ? 2 : 3));
          if (x == 0.0) continue;
          out << fmt(first_of(db.omega_rad_s[k], first_column)) << ' '
              << fmt(db.heading_rad[ib] * 180.0 / kPi) << ' ' << i + 1 << ' ' << fmt(std::abs(x))
              << ' ' << fmt(std::arg(x) * 180.0 / kPi) << ' ' << fmt(x.real()) << ' '
              << fmt(x.imag()) << '\n';
        }
      }
    }
    close_out(out, files.excitation);
  }
  if (!files.hydrostatics.empty() && db.has_hydrostatic_stiffness) {
    std::ofstream out = open_out(files.hydrostatics);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double c = db.hydrostatic_stiffness(i, j);
        if (c == 0.0) continue;
        out << i + 1 << ' ' << j + 1 << ' '
            << fmt(c / (rho * g * std::pow(len, length_power(i, j, 2)))) << '\n';
      }
    }
    close_out(out, files.hydrostatics);
  }
}

}  // namespace icesim::hydro
