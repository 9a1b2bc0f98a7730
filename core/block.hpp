#pragma once
// The block: the unit of modelling. In its constructor a block declares its continuous states
// (named segments of the global state vector), its input and output ports; it then offers const
// methods over explicit views of its state and inputs. Blocks never call each other: the System
// wires outputs to inputs and gives the integrator one flat right-hand side.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/port.hpp"
#include "core/types.hpp"

namespace icesim::core {

struct StateSegment {
  std::string name;
  std::string units;
  std::size_t offset = 0;  // within the block's state
  std::size_t size = 0;
  bool recorded = true;    // recorded segments keep a fixed size for the whole run
  bool resizable = false;  // may change size in events (never recorded)
};

struct StateId {
  std::size_t index = 0;
};
struct InputId {
  std::size_t index = 0;
};
struct OutputId {
  std::size_t index = 0;
};

// Read-only view of one block's states.
class ConstStateView {
 public:
  ConstStateView(std::span<const double> data, const std::vector<StateSegment>& segments)
      : data_(data), segments_(&segments) {}
  std::span<const double> operator[](StateId id) const {
    const StateSegment& s = (*segments_)[id.index];
    return data_.subspan(s.offset, s.size);
  }
  std::span<const double> all() const { return data_; }

 private:
  std::span<const double> data_;
  const std::vector<StateSegment>* segments_;
};

// Writable view of one block's states (or their derivatives).
class StateView {
 public:
  StateView(std::span<double> data, const std::vector<StateSegment>& segments)
      : data_(data), segments_(&segments) {}
  std::span<double> operator[](StateId id) const {
    const StateSegment& s = (*segments_)[id.index];
    return data_.subspan(s.offset, s.size);
  }
  std::span<double> all() const { return data_; }

 private:
  std::span<double> data_;
  const std::vector<StateSegment>* segments_;
};

// Writable view of one block's outputs.
class OutputView {
 public:
  OutputView(std::span<double> data, const std::vector<PortInfo>& ports)
      : data_(data), ports_(&ports) {}
  std::span<double> operator[](OutputId id) const {
    const PortInfo& p = (*ports_)[id.index];
    return data_.subspan(p.offset, p.width);
  }
  void set(OutputId id, double v) const { (*this)[id][0] = v; }
  void set(OutputId id, const Pose& v) const { encode(v, (*this)[id]); }
  void set(OutputId id, const Twist& v) const { encode(v, (*this)[id]); }
  void set(OutputId id, const Wrench& v) const { encode(v, (*this)[id]); }
  void set(OutputId id, const Vec3& v) const { encode(v, (*this)[id]); }

 private:
  std::span<double> data_;
  const std::vector<PortInfo>* ports_;
};

// What a block sees of the current evaluation: time, the step being taken, and its inputs.
class StepContext {
 public:
  StepContext(double t, double step_start, double step_size, std::span<const double> inputs,
              const std::vector<PortInfo>& input_ports)
      : t_(t),
        step_start_(step_start),
        step_size_(step_size),
        inputs_(inputs),
        input_ports_(&input_ports) {}

  double time() const { return t_; }
  // Start time and size of the step being taken. Within a Runge-Kutta step every stage sees the
  // same step_start, so history-dependent laws can integrate from it without committing.
  double step_start() const { return step_start_; }
  double step_size() const { return step_size_; }

  std::span<const double> input(InputId id) const {
    const PortInfo& p = (*input_ports_)[id.index];
    return inputs_.subspan(p.offset, p.width);
  }
  double input_scalar(InputId id) const { return input(id)[0]; }
  Pose input_pose(InputId id) const { return decode_pose(input(id)); }
  Twist input_twist(InputId id) const { return decode_twist(input(id)); }
  Wrench input_wrench(InputId id) const { return decode_wrench(input(id)); }
  Vec3 input_vec3(InputId id) const { return decode_vec3(input(id)); }

 private:
  double t_;
  double step_start_;
  double step_size_;
  std::span<const double> inputs_;
  const std::vector<PortInfo>* input_ports_;
};

// A block's states between steps, segment by segment, for discrete events that may also change
// the size of resizable segments (a winch removing cable nodes).
class StateBuffer {
 public:
  explicit StateBuffer(std::vector<std::vector<double>> segments)
      : segments_(std::move(segments)) {}
  std::vector<double>& operator[](StateId id) { return segments_[id.index]; }
  const std::vector<double>& operator[](StateId id) const { return segments_[id.index]; }
  std::vector<std::vector<double>>& segments() { return segments_; }

 private:
  std::vector<std::vector<double>> segments_;
};

// A dataset a block writes once at the end of a run (e.g. accumulated loads per hull panel).
struct FinalDataset {
  std::string name;  // written as /<block>/<name>
  std::vector<double> data;
  std::vector<std::size_t> shape;
  std::string units;
};

struct EventResult {
  bool state_changed = false;  // values were modified: the integrator restarts from them
  bool stop = false;           // end the run normally (e.g. all gear hauled in)
  std::string message;         // reason for a stop, shown to the user
};

class Block {
 public:
  explicit Block(std::string name);
  virtual ~Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<StateSegment>& state_segments() const { return states_; }
  const std::vector<PortInfo>& input_ports() const { return inputs_; }
  const std::vector<PortInfo>& output_ports() const { return outputs_; }
  std::size_t state_size() const;
  std::size_t input_width() const;
  std::size_t output_width() const;
  bool has_feedthrough() const;

  // Initial values of the block's states.
  virtual void initial_state(StateView x) const = 0;
  // Outputs at time t from the state (and, for feedthrough outputs, the inputs). Called before
  // derivatives() at every evaluation with the same context, so a block may compute shared
  // intermediate results here and reuse them in derivatives().
  virtual void outputs(const StepContext& c, ConstStateView x, OutputView y) const;
  virtual void derivatives(const StepContext& c, ConstStateView x, StateView dx) const = 0;
  // Discrete events between accepted steps. x holds the block's states after the step.
  virtual EventResult after_step(const StepContext& c, StateBuffer& x);
  virtual bool has_events() const { return false; }
  // Called once per accepted step with the accepted state, before after_step(): for history that
  // must advance exactly once per step (contact tangential springs, accumulated impulses). It
  // cannot change the state, so it never restarts the integrator and costs no copies.
  virtual void commit_step(const StepContext& c, ConstStateView x);
  virtual bool has_commit_step() const { return false; }
  // Datasets written once when the run completes.
  virtual std::vector<FinalDataset> final_datasets() const { return {}; }
  // Largest stable fixed step this block allows for explicit methods (inf when unlimited).
  virtual double stable_step_limit() const { return std::numeric_limits<double>::infinity(); }
  // Where a stable_step_limit comes from, for the message that refuses a too-large step.
  virtual std::string stable_step_reason() const { return ""; }

  // IMEX methods (imex_*, docs/integrators.md). A block may name a stiff part of derivatives()
  // that these methods treat implicitly; the System gives the integrator derivatives() minus
  // that part as the explicit part, so no term can be counted twice. The implicit part must be
  // a function of (t, x) of the block's own states only (no inputs: the Newton Jacobian is taken
  // over the block's states) and must write every entry of dx (zero where it has no part).
  virtual bool has_implicit_part() const { return false; }
  virtual void implicit_derivatives(double t, ConstStateView x, StateView dx) const;
  // Half-bandwidth of the implicit part's Jacobian in the block's state vector (0: diagonal).
  virtual std::size_t implicit_bandwidth() const { return 0; }
  // The largest stable fixed step of the explicit part alone (what limits an IMEX step).
  virtual double explicit_part_step_limit() const { return stable_step_limit(); }
  virtual std::string explicit_part_step_reason() const { return stable_step_reason(); }
  // Optional block-level solver of the IMEX stage systems (docs/integrators.md). Because the
  // implicit part depends on the block's own states only, the Newton matrix I - gamma J_I is
  // block diagonal over blocks and each block's diagonal block can be solved on its own. A block
  // that provides a solver solves (I - gamma J_i) z = b on its state slice, J_i the Jacobian of
  // implicit_derivatives() over its states; otherwise the integrator builds a difference-quotient
  // band Jacobian of the block's slice (half-bandwidth implicit_bandwidth()) and a band LU.
  virtual bool provides_implicit_solver() const { return false; }
  // Evaluates J_i at (t, x) and prepares the solve for this gamma. Returns false when the matrix
  // cannot be factored (the step is then retried smaller). Called before implicit_solve().
  virtual bool implicit_setup(double t, ConstStateView x, double gamma);
  // Overwrites b (the block's slice of the right-hand side) with z, from the last setup.
  virtual void implicit_solve(StateView b_in_z_out) const;

  // Lets StateBuffer changes of size reach the block's segment table (System only).
  void resize_segments(const std::vector<std::size_t>& sizes);

 protected:
  StateId declare_state(std::string name, std::size_t size, std::string units, bool recorded = true,
                        bool resizable = false);
  InputId declare_input(std::string name, PortType type, std::string units = "",
                        bool required = true, std::size_t vector_width = 0);
  OutputId declare_output(std::string name, PortType type, std::string units = "",
                          bool feedthrough = false, bool recorded = true,
                          std::size_t vector_width = 0);

 private:
  std::string name_;
  std::vector<StateSegment> states_;
  std::vector<PortInfo> inputs_;
  std::vector<PortInfo> outputs_;
};

}  // namespace icesim::core
