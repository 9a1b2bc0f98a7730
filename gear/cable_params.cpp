#include "gear/cable_params.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace icesim::gear {

namespace {
[[noreturn]] void bad(const std::string& key, const std::string& what, double v) {
  throw core::InputError(key + ": expected " + what + ", got " + std::to_string(v));
}
void positive(const std::string& key, double v) {
  if (!(v > 0) || !std::isfinite(v)) bad(key, "a positive number", v);
}
void non_negative(const std::string& key, double v) {
  if (!(v >= 0) || !std::isfinite(v)) bad(key, "a non-negative number", v);
}
EndKind end_kind(const std::string& s) {
  if (s == "fixed") return EndKind::kFixed;
  if (s == "attached") return EndKind::kAttached;
  return EndKind::kFree;
}
}  // namespace

void CableSection::validate(const std::string& key) const {
  if (segments < 1) bad(key + ".segments", "an integer >= 1", segments);
  positive(key + ".segment_length", segment_length_m);
  positive(key + ".mass_per_length", mass_per_length_kg_m);
  non_negative(key + ".diameter", diameter_m);
  positive(key + ".ea", axial_stiffness_n);
  non_negative(key + ".internal_damping", internal_damping_n_s);
  non_negative(key + ".cd_normal", normal_drag_coefficient);
  non_negative(key + ".cd_tangential", tangential_drag_coefficient);
  non_negative(key + ".ca_normal", normal_added_mass_coefficient);
  non_negative(key + ".ca_tangential", tangential_added_mass_coefficient);
  non_negative(key + ".bending_stiffness", bending_stiffness_n_m2);
}

CableSection CableSection::read(const core::ParamReader& r) {
  CableSection s;
  s.segments = static_cast<int>(r.integer("segments", 1, 100000));
  s.segment_length_m = r.positive("segment_length");
  s.mass_per_length_kg_m = r.positive("mass_per_length");
  s.diameter_m = r.non_negative("diameter", s.diameter_m);
  s.axial_stiffness_n = r.positive("ea");
  s.internal_damping_n_s = r.non_negative("internal_damping", s.internal_damping_n_s);
  s.normal_drag_coefficient = r.non_negative("cd_normal", s.normal_drag_coefficient);
  s.tangential_drag_coefficient = r.non_negative("cd_tangential", s.tangential_drag_coefficient);
  s.normal_added_mass_coefficient = r.non_negative("ca_normal", s.normal_added_mass_coefficient);
  s.tangential_added_mass_coefficient =
      r.non_negative("ca_tangential", s.tangential_added_mass_coefficient);
  s.bending_stiffness_n_m2 = r.non_negative("bending_stiffness", s.bending_stiffness_n_m2);
  return s;
}

void PointMass::validate(const std::string& key) const {
  if (node < 0) bad(key + ".node", "a node index >= 0", node);
  non_negative(key + ".mass", mass_kg);
  non_negative(key + ".volume", volume_m3);
  non_negative(key + ".drag_area", drag_area_m2);
  non_negative(key + ".cd", drag_coefficient);
  non_negative(key + ".ca", added_mass_coefficient);
}

PointMass PointMass::read(const core::ParamReader& r) {
  PointMass m;
  m.node = static_cast<int>(r.integer("node", 0, 1000000));
  m.mass_kg = r.non_negative("mass", 0.0);
  m.volume_m3 = r.non_negative("volume", 0.0);
  m.drag_area_m2 = r.non_negative("drag_area", 0.0);
  m.drag_coefficient = r.non_negative("cd", m.drag_coefficient);
  m.added_mass_coefficient = r.non_negative("ca", 0.0);
  return m;
}

int CableParams::segment_count() const {
  int n = 0;
  for (const auto& s : sections) n += s.segments;
  return n;
}

double CableParams::unstretched_length_m() const {
  double l = 0.0;
  for (const auto& s : sections) l += s.segments * s.segment_length_m;
  return l;
}

void CableParams::validate() const {
  if (sections.empty()) throw core::InputError("sections: expected at least one section");
  for (std::size_t i = 0; i < sections.size(); ++i)
    sections[i].validate("sections[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < point_masses.size(); ++i) {
    point_masses[i].validate("point_masses[" + std::to_string(i) + "]");
    if (point_masses[i].node > segment_count())
      bad("point_masses[" + std::to_string(i) + "].node",
          "a node index <= " + std::to_string(segment_count()), point_masses[i].node);
  }
  if (bottom_end == EndKind::kAttached)
    throw core::InputError("bottom.end: expected fixed or free, got attached");
  if (top_end == EndKind::kFree && bottom_end == EndKind::kFree)
    throw core::InputError("top.end: a line with both ends free has no support");
  if (bottom_end == EndKind::kFixed &&
      (bottom_position_m - top_position_m).norm() > unstretched_length_m() * 1.5)
    bad("bottom.position", "an anchor within 1.5 x the line length of the top",
        (bottom_position_m - top_position_m).norm());
  positive("gravity", gravity_m_s2);
  non_negative("settling_damping", settling_damping_1_s);
  seabed.validate("seabed");
  winch.validate("winch");
  if (winch.enabled && top_end == EndKind::kFree)
    throw core::InputError("winch: expected a fixed or attached top end for the winch");
  if (winch.enabled && segment_count() < winch.minimum_segments)
    bad("winch.minimum_segments", "at most the number of segments", winch.minimum_segments);
}

CableParams CableParams::read(const core::ParamReader& r) {
  CableParams p;
  p.sections.clear();
  for (const auto& s : r.list("sections")) p.sections.push_back(CableSection::read(s));
  for (const auto& m : r.optional_list("point_masses"))
    p.point_masses.push_back(PointMass::read(m));
  const auto top = r.child("top");
  p.top_end = end_kind(top.choice("end", {"fixed", "free", "attached"}, "fixed"));
  p.top_position_m = top.vec3("position", p.top_position_m);
  p.attachment_point_m = top.vec3("attachment_point", p.attachment_point_m);
  if (auto b = r.optional_child("bottom")) {
    p.bottom_end = end_kind(b->choice("end", {"fixed", "free"}, "free"));
    p.bottom_position_m = b->vec3("position", p.bottom_position_m);
  } else {
    r.mark_default("bottom");
  }
  p.gravity_m_s2 = r.positive("gravity", p.gravity_m_s2);
  p.settling_damping_1_s = r.non_negative("settling_damping", 0.0);
  if (auto s = r.optional_child("seabed")) {
    p.seabed.enabled = s->boolean("enabled", true);
    if (s->has("z")) p.seabed.z_m = s->number("z");
    p.seabed.stiffness_pa_m = s->non_negative("stiffness", p.seabed.stiffness_pa_m);
    p.seabed.damping_pa_s_m = s->non_negative("damping", p.seabed.damping_pa_s_m);
    p.seabed.friction_coefficient = s->non_negative("friction", p.seabed.friction_coefficient);
    p.seabed.friction_velocity_m_s =
        s->positive("friction_velocity", p.seabed.friction_velocity_m_s);
  } else {
    r.mark_default("seabed");
  }
  if (auto w = r.optional_child("winch")) {
    p.winch.enabled = true;
    p.winch.speed_m_s = w->number("speed", 0.0);
    p.winch.start_time_s = w->non_negative("start_time", 0.0);
    p.winch.remove_fraction = w->in_range("remove_fraction", 0.05, 0.95, p.winch.remove_fraction);
    p.winch.insert_fraction = w->in_range("insert_fraction", 1.1, 3.0, p.winch.insert_fraction);
    p.winch.minimum_segments = static_cast<int>(w->integer("minimum_segments", 1, 100000, 1));
  } else {
    r.mark_default("winch");
  }
  if (auto w = r.optional_child("water_entry")) {
    p.water_entry = w->choice("method", {"along_line", "tension_direction"}, "along_line") ==
                            "tension_direction"
                        ? WaterEntryMethod::kTensionDirection
                        : WaterEntryMethod::kAlongLine;
  } else {
    r.mark_default("water_entry");
  }
  try {
    p.validate();
  } catch (const core::InputError& e) {
    r.fail("", e.what());
  }
  return p;
}

}  // namespace icesim::gear
