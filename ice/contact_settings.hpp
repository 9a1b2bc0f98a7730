#pragma once
// The contact laws of one run, chosen per material pair (ice-ice and ice-hull), and the stable-step
// safety factor. Read from the scenario's `contact` mapping through core::ParamReader:
//   contact.ice_ice.{law, normal_stiffness, normal_damping, compressive_strength,
//                    tangential_stiffness, tangential_stiffness_ratio, friction, restitution,
//                    youngs_modulus, poisson_ratio, rolling_friction}
//   contact.ice_hull.{...the same keys...}
//   contact.safety_factor
// See docs/contact.md (keys table) for meanings, units and defaults.
#include <string>

#include "core/param_reader.hpp"
#include "ice/contact_law.hpp"
#include "ice/stable_step.hpp"

namespace icesim::ice {

struct ContactSettings {
  ContactLaw ice_ice = ViscoelasticPlasticLaw{};
  ContactLaw ice_hull = ViscoelasticPlasticLaw{};
  StableStepParams stable_step;
  // Throws core::InputError naming contact.ice_ice.<key> / contact.ice_hull.<key>.
  void validate() const;
};

// Name of a law as written in the scenario (`viscoelastic_plastic`, `hertz_mindlin`,
// `hysteretic_linear`).
std::string law_name(const ContactLaw& law);

// Reads one pair's law from its mapping (e.g. the reader of `contact.ice_ice`); absent keys take
// the defaults of docs/contact.md.
ContactLaw read_contact_law(const core::ParamReader& pair);
// Reads the whole `contact` mapping (the reader of `contact`); absent pairs take the defaults.
ContactSettings read_contact_settings(const core::ParamReader& contact);

}  // namespace icesim::ice
