#include "tools/sweep_summary.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include "core/errors.hpp"

namespace icesim::tools {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool parses_as_number(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*v);
}

std::string number_text(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

double stat(const CaseOutcome& o, const std::string& key) {
  if (o.status != "ok") return kNaN;
  const JsonValue* v = o.statistics.find(key);
  return v && v->kind == JsonValue::Kind::kNumber ? v->number : kNaN;
}

struct H5 {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5() {
    if (id >= 0) close(id);
  }
};

void check(herr_t e, const std::string& what) {
  if (e < 0) throw core::RunError("summary.h5: cannot write " + what);
}

void write_h5(const SummaryTable& t, const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    const H5 file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
    if (file.id < 0) throw core::RunError("cannot create " + tmp);
    const hsize_t rows = t.text.size();
    const H5 space{H5Screate_simple(1, &rows, nullptr), H5Sclose};
    std::string order;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (c) order += ',';
      order += t.columns[c];
      if (t.numeric[c]) {
        std::vector<double> v(rows);
        for (std::size_t r = 0; r < rows; ++r) v[r] = t.numbers[r][c];
        const H5 ds{H5Dcreate2(file.id, t.columns[c].c_str(), H5T_NATIVE_DOUBLE, space.id,
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose};
        check(ds.id, t.columns[c]);
        if (rows)
          check(H5Dwrite(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                t.columns[c]);
      } else {
        std::size_t width = 1;
        for (std::size_t r = 0; r < rows; ++r) width = std::max(width, t.text[r][c].size() + 1);
        std::vector<char> buf(rows * width, '\0');
        for (std::size_t r = 0; r < rows; ++r)
          t.text[r][c].copy(buf.data() + r * width, t.text[r][c].size());
        const H5 type{H5Tcopy(H5T_C_S1), H5Tclose};
        H5Tset_size(type.id, width);
        H5Tset_strpad(type.id, H5T_STR_NULLTERM);
        const H5 ds{H5Dcreate2(file.id, t.columns[c].c_str(), type.id, space.id, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose};
        check(ds.id, t.columns[c]);
        if (rows)
          check(H5Dwrite(ds.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), t.columns[c]);
      }
    }
    // The column order, for readers that want the CSV's layout.
    const H5 type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, order.size() + 1);
    const H5 scalar{H5Screate(H5S_SCALAR), H5Sclose};
    const H5 attr{H5Acreate2(file.id, "columns", type.id, scalar.id, H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose};
    check(attr.id, "the columns attribute");
    check(H5Awrite(attr.id, type.id, order.c_str()), "the columns attribute");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw core::RunError("cannot rename " + tmp + ": " + ec.message());
}

}  // namespace

SummaryTable summary_table(const SweepSpec& spec, const std::vector<CaseOutcome>& outcomes) {
  std::set<std::string> regions;
  for (const CaseOutcome& o : outcomes)
    if (o.status == "ok")
      if (const JsonValue* m = o.statistics.find("median_floes"))
        for (const auto& [r, v] : m->members) regions.insert(r);
  SummaryTable t;
  t.columns.push_back("case_id");
  for (const std::string& p : spec.parameter_names) t.columns.push_back(p);
  for (const char* s : {"significant_force", "peak_count", "max_force", "mean_force"})
    t.columns.push_back(s);
  for (const std::string& r : regions) t.columns.push_back("median_floes_" + r);
  for (const char* s : {"wall_time_s", "status", "error"}) t.columns.push_back(s);
  const std::size_t np = spec.parameter_names.size();
  t.numeric.assign(t.columns.size(), true);
  t.numeric[0] = false;
  t.numeric[t.columns.size() - 1] = false;
  t.numeric[t.columns.size() - 2] = false;
  for (std::size_t r = 0; r < spec.cases.size(); ++r) {
    const SweepCase& c = spec.cases[r];
    const CaseOutcome& o = outcomes[r];
    std::vector<std::string> text = {c.id};
    std::vector<double> num = {kNaN};
    for (std::size_t p = 0; p < np; ++p) {
      double v = kNaN;
      if (!parses_as_number(c.parameters[p].second, &v)) t.numeric[1 + p] = false;
      text.push_back(c.parameters[p].second);
      num.push_back(v);
    }
    for (const char* s : {"significant_force_n", "peak_count", "max_force_n", "mean_force_n"}) {
      num.push_back(stat(o, s));
      text.push_back(number_text(num.back()));
    }
    const JsonValue* med = o.status == "ok" ? o.statistics.find("median_floes") : nullptr;
    for (const std::string& reg : regions) {
      const JsonValue* v = med ? med->find(reg) : nullptr;
      num.push_back(v && v->kind == JsonValue::Kind::kNumber ? v->number : kNaN);
      text.push_back(number_text(num.back()));
    }
    num.push_back(o.status == "pending" ? kNaN : o.wall_time_s);
    text.push_back(number_text(num.back()));
    num.insert(num.end(), {kNaN, kNaN});
    text.push_back(o.status);
    text.push_back(o.error);
    t.text.push_back(std::move(text));
    t.numbers.push_back(std::move(num));
  }
  return t;
}

void write_summary(const SweepSpec& spec, const std::vector<CaseOutcome>& outcomes,
                   const std::string& out_dir) {
  const SummaryTable t = summary_table(spec, outcomes);
  std::string csv;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (c) csv += ',';
    csv += t.columns[c];
  }
  csv += "\n";
  for (const auto& row : t.text) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) csv += ',';
      csv += csv_field(row[c]);
    }
    csv += "\n";
  }
  const std::filesystem::path dir(out_dir);
  write_file_atomic((dir / "summary.csv").string(), csv);
  write_h5(t, (dir / "summary.h5").string());
}

}  // namespace icesim::tools
