#pragma once
// Parameters of the lumped-mass cable (Hall & Goupee 2015, MoorDyn-style): sections of segments
// listed from the top end to the bottom end, point masses at nodes, end conditions, seabed, winch.
#include <string>
#include <vector>

#include "core/param_reader.hpp"
#include "core/types.hpp"
#include "gear/seabed_contact.hpp"
#include "gear/winch.hpp"

namespace icesim::gear {

// A run of equal segments: rope, or a heavier, shorter pot section.
struct CableSection {
  int segments = 10;
  double segment_length_m = 1.0;      // unstretched
  double mass_per_length_kg_m = 1.0;  // in air
  double diameter_m = 0.02;           // hydrodynamic; displaced volume pi d^2 / 4 per metre
  double axial_stiffness_n = 1.0e6;   // EA
  double internal_damping_n_s = 0.0;  // C_int: tension += C_int * strain rate (Kelvin-Voigt)
  double normal_drag_coefficient = 1.2;
  double tangential_drag_coefficient = 0.008;
  double normal_added_mass_coefficient = 1.0;
  double tangential_added_mass_coefficient = 0.0;
  double bending_stiffness_n_m2 = 0.0;  // EI; 0: no bending (gear/cable_bending.hpp)

  void validate(const std::string& key) const;
  static CableSection read(const core::ParamReader& r);
};

// An extra lumped body at a node (a pot, a clump weight, a buoy).
struct PointMass {
  int node = 0;  // counted from the top node (0)
  double mass_kg = 0.0;
  double volume_m3 = 0.0;
  double drag_area_m2 = 0.0;  // projected area for the isotropic drag
  double drag_coefficient = 1.0;
  double added_mass_coefficient = 0.0;

  void validate(const std::string& key) const;
  static PointMass read(const core::ParamReader& r);
};

enum class EndKind { kFixed, kFree, kAttached };
// Water-entry point: where the line crosses z = 0 (interpolated between nodes), or where the
// straight line from the top along the top segment's tension direction does (REFERENCES.md
// sec. 5: "found from the direction of the tension at the gear's end").
enum class WaterEntryMethod { kAlongLine, kTensionDirection };

struct CableParams {
  std::vector<CableSection> sections{CableSection{}};
  std::vector<PointMass> point_masses;
  EndKind top_end = EndKind::kFixed;         // fixed point, free, or attached to top_pose/top_twist
  EndKind bottom_end = EndKind::kFree;       // fixed (anchor) or free; never attached
  core::Vec3 top_position_m{0.0, 0.0, 0.0};  // fixed top, or initial top when attached/free
  core::Vec3 bottom_position_m{0.0, 0.0, -10.0};  // anchor, or where the initial line points
  core::Vec3 attachment_point_m{0.0, 0.0, 0.0};   // attached top: point in the top_pose body frame
  double gravity_m_s2 = 9.80665;                  // used when the scenario has no water
  double settling_damping_1_s = 0.0;  // artificial -c m v on every node, for static solutions
  SeabedParams seabed;
  WinchParams winch;
  WaterEntryMethod water_entry = WaterEntryMethod::kAlongLine;

  int segment_count() const;
  double unstretched_length_m() const;
  void validate() const;  // throws core::InputError naming the key
  static CableParams read(const core::ParamReader& r);
};

}  // namespace icesim::gear
