#include "core/block_registry.hpp"

#include <filesystem>

#include "core/prescribed_motion_block.hpp"
#include "core/rigid_body_block.hpp"

namespace icesim::core {

std::string BuildContext::resolve_path(const std::string& file) const {
  const std::filesystem::path p(file);
  if (p.is_absolute() || scenario_dir.empty()) return file;
  return (std::filesystem::path(scenario_dir) / p).lexically_normal().string();
}

void BlockRegistry::add(const std::string& type, std::string description, BlockFactory factory) {
  entries_[type] = Entry{std::move(description), std::move(factory)};
}

const BlockFactory* BlockRegistry::find(const std::string& type) const {
  auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second.factory;
}

std::vector<std::string> BlockRegistry::types() const {
  std::vector<std::string> t;
  for (const auto& [k, v] : entries_) t.push_back(k);
  return t;
}

const std::string& BlockRegistry::description(const std::string& type) const {
  return entries_.at(type).description;
}

void register_core_blocks(BlockRegistry& registry) {
  registry.add("rigid_body", "a free 6-DOF rigid body (Newton-Euler, quaternion attitude)",
               [](const std::string& name, const ParamReader& r, BuildContext&) {
                 return std::make_unique<RigidBodyBlock>(name, RigidBodyBlock::Params::read(r));
               });
  registry.add("prescribed_motion",
               "a body moving kinematically at constant velocity (and yaw rate) from a pose",
               [](const std::string& name, const ParamReader& r, BuildContext&) {
                 return std::make_unique<PrescribedMotionBlock>(
                     name, PrescribedMotionBlock::Params::read(r));
               });
}

}  // namespace icesim::core
