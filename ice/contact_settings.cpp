#include "ice/contact_settings.hpp"

#include <vector>

namespace icesim::ice {

namespace {

void validate_law(const ContactLaw& law, const std::string& key) {
  std::visit([&](const auto& l) { l.params.validate(key); }, law);
}

// A two-material value ([a, b]) or one number for both.
std::pair<double, double> pair_of(const core::ParamReader& r, const std::string& key,
                                  double fallback) {
  if (!r.has(key)) {
    r.mark_default(key);
    return {fallback, fallback};
  }
  const YAML::Node n = r.raw(key);
  if (n.IsScalar()) {
    const double v = r.number(key);
    return {v, v};
  }
  const std::vector<double> v = r.numbers(key);
  r.require(v.size() == 2, key, "one number or a list of two numbers [a, b]");
  return {v[0], v[1]};
}

}  // namespace

void ContactSettings::validate() const {
  validate_law(ice_ice, "contact.ice_ice");
  validate_law(ice_hull, "contact.ice_hull");
  stable_step.validate("contact");
}

std::string law_name(const ContactLaw& law) {
  switch (law.index()) {
    case 0:
      return "viscoelastic_plastic";
    case 1:
      return "hertz_mindlin";
    default:
      return "hysteretic_linear";
  }
}

ContactLaw read_contact_law(const core::ParamReader& r) {
  const std::string law =
      r.choice("law", {"viscoelastic_plastic", "hertz_mindlin", "hysteretic_linear"},
               "viscoelastic_plastic");
  ContactLaw out;
  if (law == "viscoelastic_plastic") {
    ViscoelasticPlasticParams p;
    p.normal_stiffness_n_m = r.positive("normal_stiffness", p.normal_stiffness_n_m);
    // One dashpot for every pair (normal_damping) or one damping ratio (restitution).
    r.require(!(r.has("restitution") && r.has("normal_damping")), "restitution",
              "either restitution or normal_damping, not both");
    if (r.has("restitution")) {
      p.set_restitution(r.in_range("restitution", kMinLinearRestitution, 1.0));
    } else {
      p.normal_damping_n_s_m = r.non_negative("normal_damping", p.normal_damping_n_s_m);
    }
    p.compressive_strength_pa = r.positive("compressive_strength", p.compressive_strength_pa);
    p.yield_overlap_m = r.non_negative("yield_overlap", p.yield_overlap_m);
    p.tangential_stiffness_n_m = r.non_negative("tangential_stiffness", p.tangential_stiffness_n_m);
    p.friction = r.non_negative("friction", p.friction);
    p.validate(r.path());
    out = ViscoelasticPlasticLaw{p};
  } else if (law == "hertz_mindlin") {
    HertzMindlinParams p;
    const auto [ea, eb] = pair_of(r, "youngs_modulus", p.youngs_modulus_a_pa);
    const auto [va, vb] = pair_of(r, "poisson_ratio", p.poisson_ratio_a);
    p.youngs_modulus_a_pa = ea;
    p.youngs_modulus_b_pa = eb;
    p.poisson_ratio_a = va;
    p.poisson_ratio_b = vb;
    p.restitution = r.number("restitution", p.restitution);
    p.friction = r.non_negative("friction", p.friction);
    p.rolling_friction = r.non_negative("rolling_friction", p.rolling_friction);
    p.validate(r.path());
    out = HertzMindlinLaw{p};
  } else {
    HystereticLinearParams p;
    p.loading_stiffness_n_m = r.positive("normal_stiffness", p.loading_stiffness_n_m);
    p.restitution = r.number("restitution", p.restitution);
    p.tangential_stiffness_ratio =
        r.non_negative("tangential_stiffness_ratio", p.tangential_stiffness_ratio);
    p.friction = r.non_negative("friction", p.friction);
    p.validate(r.path());
    out = HystereticLinearLaw{p};
  }
  return out;
}

ContactSettings read_contact_settings(const core::ParamReader& contact) {
  ContactSettings s;
  if (auto c = contact.optional_child("ice_ice")) s.ice_ice = read_contact_law(*c);
  if (auto c = contact.optional_child("ice_hull")) s.ice_hull = read_contact_law(*c);
  s.stable_step.safety_factor =
      contact.in_range("safety_factor", 1e-3, 1.0, s.stable_step.safety_factor);
  s.validate();
  return s;
}

}  // namespace icesim::ice
