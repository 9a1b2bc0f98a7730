#pragma once
// The assembled system: blocks, the connections between their ports, and one flat state vector.
// It checks that every required input is connected and that types match, orders the blocks so
// that direct-feedthrough outputs are computed after the outputs they read (refusing algebraic
// loops), and evaluates outputs then derivatives as one right-hand side for the integrator.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/block.hpp"

namespace icesim::core {

class System {
 public:
  // Adds a block; names must be unique.
  Block& add(std::unique_ptr<Block> block);
  // Connects "block.output" to "block.input". `where` locates the connection in the scenario
  // file for messages. Several outputs may feed one wrench input: they are summed.
  void connect(const std::string& from, const std::string& to, const std::string& where = "");
  // Checks connections, orders the blocks and lays out the state vector. Call once after all
  // blocks and connections are added; throws InputError on a wiring problem.
  void finalize();

  std::size_t state_size() const { return state_size_; }
  std::size_t block_count() const { return blocks_.size(); }
  const Block& block(std::size_t i) const { return *blocks_[i]; }
  Block& block(std::size_t i) { return *blocks_[i]; }
  std::size_t state_offset(std::size_t i) const { return state_offsets_[i]; }
  // Index of the block with this name, or -1.
  long find(const std::string& name) const;

  void initial_state(std::span<double> x) const;
  // Outputs in dependency order, then all derivatives.
  void evaluate(double t, double step_start, double step_size, std::span<const double> x,
                std::span<double> dx);
  // Outputs only (for the recorder) at the accepted state.
  void evaluate_outputs(double t, std::span<const double> x);
  std::span<const double> outputs_of(std::size_t i) const { return output_buffers_[i]; }

  // Discrete events after an accepted step, block by block. The state vector may change size;
  // `resized` tells the caller to rebuild the integrator, `changed` to restart it.
  EventResult after_step(double t, double step_start, double step_size, std::vector<double>& x,
                         bool& changed, bool& resized);
  bool has_events() const;
  // Block::commit_step for every block that has one, at the accepted state.
  void commit_step(double t, double step_start, double step_size, std::span<const double> x);
  bool has_commit_step() const;

  // The smallest stable step any block allows, and which block and why. With
  // explicit_part_only, the limits of the blocks' explicit parts (for IMEX methods).
  double stable_step_limit(std::string* reason, bool explicit_part_only = false) const;

  // IMEX split (Block::implicit_derivatives). The implicit part is the sum of the blocks'
  // implicit parts (zero for the states of blocks without one); the explicit part is evaluate()
  // minus it. implicit_bandwidth() is the largest half-bandwidth of any block's implicit part.
  bool has_implicit_part() const;
  std::size_t implicit_bandwidth() const;
  void evaluate_implicit(double t, std::span<const double> x, std::span<double> dx) const;
  void evaluate_explicit(double t, double step_start, double step_size, std::span<const double> x,
                         std::span<double> dx);

 private:
  struct Source {
    std::size_t block = 0;
    std::size_t offset = 0;  // in the source block's output buffer
    std::size_t width = 0;
  };
  struct InputBinding {
    std::size_t offset = 0;  // in the target block's input buffer
    std::vector<Source> sources;
  };
  struct PendingConnection {
    std::string from, to, where;
  };

  void gather_inputs(std::size_t i);
  void layout();

  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<PendingConnection> pending_;
  std::vector<std::vector<InputBinding>> bindings_;  // per block, per input port
  std::vector<std::vector<double>> input_buffers_;
  std::vector<std::vector<double>> output_buffers_;
  std::vector<std::size_t> order_;  // evaluation order of outputs
  std::vector<std::size_t> state_offsets_;
  std::size_t state_size_ = 0;
  std::vector<double> implicit_scratch_;  // evaluate_explicit's implicit part, state-sized
  bool finalized_ = false;
};

}  // namespace icesim::core
