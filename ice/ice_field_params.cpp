#include "ice/ice_field_params.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "ice/floe_field_io.hpp"

namespace icesim::ice {

void IceFieldParams::validate() const {
  if (source == FloeFieldSource::kGenerate) generate.validate();
  if (source == FloeFieldSource::kFile && file.empty())
    throw core::InputError("field.file: expected a file name");
  // Floes lighter than water only: a floe denser than water sinks out of the model.
  if (!(density_kg_m3 > 0.0 && density_kg_m3 < 1000.0))
    throw core::InputError("density: expected a number in (0, 1000) kg/m3, got " +
                           std::to_string(density_kg_m3));
  hydro.validate();
  if (!(hydro_interval_s >= 0.0) || !std::isfinite(hydro_interval_s))
    throw core::InputError("hydro_interval: expected a non-negative number, got " +
                           std::to_string(hydro_interval_s));
  if (!drift_velocity_m_s.allFinite())
    throw core::InputError("drift_velocity: expected finite numbers");
}

IceFieldParams IceFieldParams::read(const core::ParamReader& r, const core::BuildContext& context) {
  IceFieldParams p;
  const core::ParamReader field = r.child("field");
  const bool has_gen = field.has("generate"), has_file = field.has("file");
  field.require(has_gen != has_file, "", "exactly one of `generate` or `file`");
  if (has_file) {
    p.source = FloeFieldSource::kFile;
    p.file = context.resolve_path(field.string("file"));
  } else {
    p.source = FloeFieldSource::kGenerate;
    const core::ParamReader g = field.child("generate");
    FloeFieldParams& f = p.generate;
    f.width_m = g.positive("width", f.width_m);
    f.length_m = g.positive("length", f.length_m);
    f.concentration = g.in_range("concentration", 0.01, 0.90, f.concentration);
    f.thickness_m = g.positive("thickness", f.thickness_m);
    f.thickness_spread = g.in_range("thickness_spread", 0.0, 0.99, f.thickness_spread);
    const std::vector<core::ParamReader> classes = g.optional_list("size_classes");
    if (classes.empty()) {
      f.floe_size_m = g.positive("floe_size", f.floe_size_m);
      f.size_spread = g.in_range("size_spread", 0.0, 0.99, f.size_spread);
    } else {
      for (const core::ParamReader& c : classes) {
        FloeSizeClass s;
        s.fraction = c.in_range("fraction", 0.0, 1.0);
        s.min_size_m = c.positive("min_size");
        s.max_size_m = c.positive("max_size");
        c.require(s.max_size_m >= s.min_size_m, "max_size", "a size >= min_size");
        f.size_classes.push_back(s);
      }
    }
    f.size_class_basis = g.choice("size_class_basis", {"number", "area"}, "number") == "area"
                             ? SizeClassBasis::kArea
                             : SizeClassBasis::kNumber;
    f.seed = static_cast<std::uint64_t>(
        g.integer("seed", 0, 4294967295L, static_cast<long>(context.seed)));
    const std::vector<double> off = g.numbers("offset", {0.0, 0.0});
    g.require(off.size() == 2, "offset", "[x, y] in m");
    p.offset_m = core::Vec2(off[0], off[1]);
    try {
      f.validate();
    } catch (const core::InputError& e) {
      g.fail("", e.what());
    }
  }
  p.density_kg_m3 = r.in_range("density", 1.0, 999.0, p.density_kg_m3);
  hydro::FloeHydroParams& h = p.hydro;
  h.drag_coefficient = r.non_negative("drag_coefficient", h.drag_coefficient);
  h.vertical_drag_coefficient =
      r.non_negative("vertical_drag_coefficient", h.vertical_drag_coefficient);
  h.skin_friction_coefficient =
      r.non_negative("skin_friction_coefficient", h.skin_friction_coefficient);
  h.panel_size_m = r.non_negative("panel_size", h.panel_size_m);
  h.model = r.choice("hydro_model", {"panel", "local_plane"}, "panel") == "local_plane"
                ? hydro::FloeHydroModel::local_plane
                : hydro::FloeHydroModel::panel;
  h.waterplane_average = r.boolean("waterplane_average", h.waterplane_average);
  h.froude_krylov = r.boolean("wave_pressure", h.froude_krylov);
  h.diffraction = r.boolean("diffraction", h.diffraction);
  if (const auto am = r.optional_child("added_mass")) {
    h.added_mass.enabled = am->boolean("enabled", h.added_mass.enabled);
    h.added_mass.free_surface_factor =
        am->in_range("free_surface_factor", 0.0, 1.0, h.added_mass.free_surface_factor);
  } else {
    r.mark_default("added_mass");
  }
  p.hydro_interval_s = r.non_negative("hydro_interval", p.hydro_interval_s);
  p.hold_restoring_correction = r.boolean("hydro_hold_correction", p.hold_restoring_correction);
  const std::vector<double> drift = r.numbers("drift_velocity", {0.0, 0.0});
  r.require(drift.size() == 2 || drift.size() == 3, "drift_velocity", "[u, v] or [u, v, w] in m/s");
  p.drift_velocity_m_s = core::Vec3(drift[0], drift[1], drift.size() == 3 ? drift[2] : 0.0);
  p.start_with_the_water = r.boolean("start_with_the_water", p.start_with_the_water);
  p.record_states = r.boolean("record_states", p.record_states);
  p.validate();
  if (const auto c = r.optional_child("contact")) {
    p.contact_enabled = true;
    p.contact = read_contact_settings(*c);
  }
  if (const auto h = r.optional_child("hull")) {
    p.hull_mesh_file = context.resolve_path(h->string("mesh"));
    if (!p.contact_enabled)
      r.fail("hull", "a `contact` section too (a hull only acts through contact)");
  }
  p.regions = read_detection_regions(r);
  p.active = read_active_region(r);
  if (const auto stop = r.optional_child("stop_when_empty")) {
    const YAML::Node names = stop->raw("regions");
    stop->require(names.IsSequence() && names.size() > 0, "regions",
                  "a list of detection-region names");
    for (const YAML::Node& n : names) {
      const std::string name = n.as<std::string>();
      std::size_t k = 0;
      while (k < p.regions.size() && p.regions[k].name != name) ++k;
      stop->require(k < p.regions.size(), "regions", "names of regions under `regions`");
      p.stop_regions.push_back(k);
    }
    p.stop_after_s = stop->non_negative("after", 0.0);
  }
  return p;
}

FloeField make_floe_field(const IceFieldParams& p) {
  if (p.source == FloeFieldSource::kFile) return read_floe_field_csv(p.file);
  const FloeField g = generate_floe_field(p.generate).field;
  if (p.offset_m.isZero()) return g;
  FloeField out;
  out.reserve(g.size(), g.all_x_m().size());
  core::Polygon2 outline;
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.outline(i, outline);
    for (core::Vec2& v : outline) v += p.offset_m;
    out.add_floe(outline, g.thickness_m(i));
  }
  return out;
}

}  // namespace icesim::ice
