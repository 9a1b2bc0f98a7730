#include "core/block_registry.hpp"
#include "tools/cli.hpp"

namespace icesim::tools {

const core::BlockRegistry& block_catalog() {
  static const core::BlockRegistry registry = [] {
    core::BlockRegistry r;
    core::register_core_blocks(r);
    return r;
  }();
  return registry;
}

}  // namespace icesim::tools
