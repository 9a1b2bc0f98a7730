#include "ice/floe_field_io.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"

namespace icesim::ice {

void write_floe_field_csv(const std::filesystem::path& path, const FloeField& field) {
  // Written under a temporary name and renamed when complete: never a half-written field.
  const std::string tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) throw core::RunError(path.string() + ": cannot open for writing");
  bool ok = std::fputs("floe_id,thickness,x,y\n", f) >= 0;
  for (std::size_t i = 0; i < field.size() && ok; ++i) {
    const auto xs = field.x_m(i);
    const auto ys = field.y_m(i);
    for (std::size_t k = 0; k < xs.size() && ok; ++k) {
      ok = std::fprintf(f, "%zu,%.17g,%.17g,%.17g\n", i, field.thickness_m(i), xs[k], ys[k]) > 0;
    }
  }
  ok = (std::fclose(f) == 0) && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::remove(tmp.c_str());
    throw core::RunError(path.string() + ": write failed");
  }
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

struct PendingFloe {
  unsigned long long id = 0;
  std::size_t first_line = 0;
  double thickness = 0.0;
  core::Polygon2 outline;
};

}  // namespace

FloeField read_floe_field_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path.string() + ": cannot open floe-field file");
  const auto at = [&](std::size_t line) {
    return path.string() + ":" + std::to_string(line) + ": ";
  };
  std::string line;
  std::size_t line_no = 0;
  if (!std::getline(in, line) || trim(line) != "floe_id,thickness,x,y") {
    throw core::InputError(at(1) + "expected the header 'floe_id,thickness,x,y', got '" +
                           std::string(trim(line)) + "'");
  }
  line_no = 1;
  FloeField field;
  PendingFloe cur;
  bool have = false;
  std::map<unsigned long long, std::size_t> seen;  // floe id -> its first line
  const auto finish = [&]() {
    const std::string who = at(cur.first_line) + "floe " + std::to_string(cur.id) + ": ";
    if (cur.outline.size() < 3) {
      throw core::InputError(who + "expected at least 3 vertices, got " +
                             std::to_string(cur.outline.size()));
    }
    const double a = core::signed_area(cur.outline);
    if (!(a > 0.0)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", a);
      throw core::InputError(
          who + "expected counter-clockwise vertices (positive signed area), got " + buf + " m2");
    }
    if (!core::is_convex(cur.outline)) throw core::InputError(who + "expected a convex outline");
    field.add_floe(cur.outline, cur.thickness);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view row = trim(line);
    if (row.empty()) continue;
    std::string_view cols[4];
    std::size_t count = 0, start = 0;
    for (std::size_t k = 0; k <= row.size(); ++k) {
      if (k == row.size() || row[k] == ',') {
        if (count < 4) cols[count] = trim(row.substr(start, k - start));
        ++count;
        start = k + 1;
      }
    }
    if (count != 4) {
      throw core::InputError(at(line_no) +
                             "expected 4 comma-separated values (floe_id,thickness,x,y), got " +
                             std::to_string(count));
    }
    unsigned long long id = 0;
    {
      const auto [p, ec] = std::from_chars(cols[0].data(), cols[0].data() + cols[0].size(), id);
      if (ec != std::errc() || p != cols[0].data() + cols[0].size() || cols[0].empty()) {
        throw core::InputError(at(line_no) + "floe_id: expected a non-negative integer, got '" +
                               std::string(cols[0]) + "'");
      }
    }
    double thickness = 0.0, x = 0.0, y = 0.0;
    if (!parse_double(cols[1], thickness) || !(thickness > 0.0)) {
      throw core::InputError(at(line_no) +
                             "thickness: expected a positive number of metres, got '" +
                             std::string(cols[1]) + "'");
    }
    if (!parse_double(cols[2], x)) {
      throw core::InputError(at(line_no) + "x: expected a finite number of metres, got '" +
                             std::string(cols[2]) + "'");
    }
    if (!parse_double(cols[3], y)) {
      throw core::InputError(at(line_no) + "y: expected a finite number of metres, got '" +
                             std::string(cols[3]) + "'");
    }
    if (!have || id != cur.id) {
      if (have) finish();
      if (const auto it = seen.find(id); it != seen.end()) {
        throw core::InputError(at(line_no) + "floe " + std::to_string(id) +
                               ": expected the rows of a floe to be contiguous (it began on line " +
                               std::to_string(it->second) + ")");
      }
      seen.emplace(id, line_no);
      cur = PendingFloe{id, line_no, thickness, {}};
      have = true;
    } else if (thickness != cur.thickness) {
      throw core::InputError(at(line_no) + "floe " + std::to_string(id) +
                             ": expected one thickness per floe (line " +
                             std::to_string(cur.first_line) + " has a different one), got '" +
                             std::string(cols[1]) + "'");
    }
    cur.outline.emplace_back(x, y);
  }
  if (!have) throw core::InputError(at(line_no) + "expected at least one floe after the header");
  finish();
  return field;
}

}  // namespace icesim::ice
