#include "core/block.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/errors.hpp"

namespace icesim::core {

Block::Block(std::string name) : name_(std::move(name)) {}

std::size_t Block::state_size() const {
  return states_.empty() ? 0 : states_.back().offset + states_.back().size;
}
std::size_t Block::input_width() const {
  return inputs_.empty() ? 0 : inputs_.back().offset + inputs_.back().width;
}
std::size_t Block::output_width() const {
  return outputs_.empty() ? 0 : outputs_.back().offset + outputs_.back().width;
}
bool Block::has_feedthrough() const {
  for (const auto& p : outputs_) {
    if (p.feedthrough) return true;
  }
  return false;
}

void Block::outputs(const StepContext&, ConstStateView, OutputView) const {}
EventResult Block::after_step(const StepContext&, StateBuffer&) { return {}; }
void Block::commit_step(const StepContext&, ConstStateView) {}

void Block::resize_segments(const std::vector<std::size_t>& sizes) {
  std::size_t offset = 0;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (sizes[i] != states_[i].size && !states_[i].resizable)
      throw std::logic_error(name_ + ": state '" + states_[i].name + "' is not resizable");
    states_[i].offset = offset;
    states_[i].size = sizes[i];
    offset += sizes[i];
  }
}

StateId Block::declare_state(std::string name, std::size_t size, std::string units, bool recorded,
                             bool resizable) {
  StateSegment s;
  s.name = std::move(name);
  s.units = std::move(units);
  s.offset = state_size();
  s.size = size;
  s.recorded = recorded && !resizable;
  s.resizable = resizable;
  states_.push_back(std::move(s));
  return StateId{states_.size() - 1};
}

InputId Block::declare_input(std::string name, PortType type, std::string units, bool required,
                             std::size_t vector_width) {
  PortInfo p;
  p.name = std::move(name);
  p.type = type;
  p.width = port_width(type, vector_width);
  p.units = std::move(units);
  p.required = required;
  p.offset = input_width();
  inputs_.push_back(std::move(p));
  return InputId{inputs_.size() - 1};
}

OutputId Block::declare_output(std::string name, PortType type, std::string units, bool feedthrough,
                               bool recorded, std::size_t vector_width) {
  PortInfo p;
  p.name = std::move(name);
  p.type = type;
  p.width = port_width(type, vector_width);
  p.units = std::move(units);
  p.feedthrough = feedthrough;
  p.recorded = recorded;
  p.offset = output_width();
  outputs_.push_back(std::move(p));
  return OutputId{outputs_.size() - 1};
}

void Block::implicit_derivatives(double, ConstStateView, StateView dx) const {
  std::fill(dx.all().begin(), dx.all().end(), 0.0);
}

bool Block::implicit_setup(double, ConstStateView, double) {
  throw RunError(name_ + ": implicit_setup called on a block without its own implicit solver");
}

void Block::implicit_solve(StateView) const {
  throw RunError(name_ + ": implicit_solve called on a block without its own implicit solver");
}

}  // namespace icesim::core
