#include "core/system.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"

namespace icesim::core {

namespace {

std::pair<std::string, std::string> split_port(const std::string& s, const std::string& where) {
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size())
    throw InputError(where + ": expected \"block.port\", got \"" + s + "\"");
  return {s.substr(0, dot), s.substr(dot + 1)};
}

}  // namespace

Block& System::add(std::unique_ptr<Block> block) {
  if (finalized_) throw std::logic_error("System::add after finalize");
  if (find(block->name()) >= 0) throw InputError("two blocks are named '" + block->name() + "'");
  blocks_.push_back(std::move(block));
  return *blocks_.back();
}

long System::find(const std::string& name) const {
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    if (blocks_[i]->name() == name) return static_cast<long>(i);
  }
  return -1;
}

void System::connect(const std::string& from, const std::string& to, const std::string& where) {
  pending_.push_back({from, to, where.empty() ? std::string("connection") : where});
}

void System::finalize() {
  const std::size_t n = blocks_.size();
  bindings_.assign(n, {});
  input_buffers_.assign(n, {});
  output_buffers_.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    bindings_[i].resize(blocks_[i]->input_ports().size());
    for (std::size_t k = 0; k < blocks_[i]->input_ports().size(); ++k)
      bindings_[i][k].offset = blocks_[i]->input_ports()[k].offset;
    input_buffers_[i].assign(blocks_[i]->input_width(), 0.0);
    output_buffers_[i].assign(blocks_[i]->output_width(), 0.0);
  }

  // Resolve connections.
  for (const auto& c : pending_) {
    const auto [fb, fp] = split_port(c.from, c.where);
    const auto [tb, tp] = split_port(c.to, c.where);
    const long src = find(fb);
    const long dst = find(tb);
    if (src < 0) throw InputError(c.where + ": no block named '" + fb + "'");
    if (dst < 0) throw InputError(c.where + ": no block named '" + tb + "'");
    const auto& outs = blocks_[src]->output_ports();
    const auto& ins = blocks_[dst]->input_ports();
    // Named references for the lambdas: capturing a structured binding is C++20, which clang
    // implements from version 16 only (Debian 12 has 14).
    const std::string& from_port = fp;
    const std::string& to_port = tp;
    auto out_it =
        std::find_if(outs.begin(), outs.end(), [&](const auto& p) { return p.name == from_port; });
    auto in_it =
        std::find_if(ins.begin(), ins.end(), [&](const auto& p) { return p.name == to_port; });
    auto names = [](const std::vector<PortInfo>& ports) {
      std::string s;
      for (const auto& p : ports) s += (s.empty() ? "" : ", ") + p.name;
      return s.empty() ? std::string("none") : s;
    };
    if (out_it == outs.end())
      throw InputError(c.where + ": block '" + fb + "' has no output '" + fp +
                       "' (outputs: " + names(outs) + ")");
    if (in_it == ins.end())
      throw InputError(c.where + ": block '" + tb + "' has no input '" + tp +
                       "' (inputs: " + names(ins) + ")");
    if (out_it->type != in_it->type || out_it->width != in_it->width)
      throw InputError(c.where + ": cannot connect " + c.from + " (" +
                       port_type_name(out_it->type) + ") to " + c.to + " (" +
                       port_type_name(in_it->type) + ")");
    InputBinding& b = bindings_[dst][static_cast<std::size_t>(in_it - ins.begin())];
    if (!b.sources.empty() && in_it->type != PortType::kWrench)
      throw InputError(c.where + ": input " + c.to +
                       " is already connected (only wrench inputs sum several sources)");
    b.sources.push_back(Source{static_cast<std::size_t>(src), out_it->offset, out_it->width});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto& ins = blocks_[i]->input_ports();
    for (std::size_t k = 0; k < ins.size(); ++k) {
      if (ins[k].required && bindings_[i][k].sources.empty())
        throw InputError("input " + blocks_[i]->name() + "." + ins[k].name + " (" +
                         port_type_name(ins[k].type) +
                         ") is not connected: add it to 'connections'");
    }
  }

  // Order: a feedthrough block comes after the blocks whose outputs it reads (Kahn's algorithm).
  std::vector<std::vector<std::size_t>> deps(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!blocks_[i]->has_feedthrough()) continue;
    for (const auto& b : bindings_[i])
      for (const auto& s : b.sources)
        if (s.block != i) deps[i].push_back(s.block);
  }
  std::vector<int> state(n, 0);  // 0 new, 1 visiting, 2 done
  order_.clear();
  std::vector<std::size_t> stack;
  auto visit = [&](auto&& self, std::size_t i) -> void {
    if (state[i] == 2) return;
    if (state[i] == 1)
      throw InputError("algebraic loop through block '" + blocks_[i]->name() +
                       "': its feedthrough outputs depend on themselves");
    state[i] = 1;
    for (std::size_t d : deps[i]) self(self, d);
    state[i] = 2;
    order_.push_back(i);
  };
  for (std::size_t i = 0; i < n; ++i) visit(visit, i);

  layout();
  finalized_ = true;
}

void System::layout() {
  state_offsets_.resize(blocks_.size());
  state_size_ = 0;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    state_offsets_[i] = state_size_;
    state_size_ += blocks_[i]->state_size();
  }
}

void System::initial_state(std::span<double> x) const {
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = *blocks_[i];
    b.initial_state(StateView(x.subspan(state_offsets_[i], b.state_size()), b.state_segments()));
  }
}

void System::gather_inputs(std::size_t i) {
  std::vector<double>& buf = input_buffers_[i];
  for (const auto& b : bindings_[i]) {
    if (b.sources.empty()) continue;  // optional input left unconnected stays zero
    const Source& first = b.sources.front();
    const std::vector<double>& src0 = output_buffers_[first.block];
    for (std::size_t k = 0; k < first.width; ++k) buf[b.offset + k] = src0[first.offset + k];
    for (std::size_t s = 1; s < b.sources.size(); ++s) {
      const Source& src = b.sources[s];
      const std::vector<double>& out = output_buffers_[src.block];
      for (std::size_t k = 0; k < src.width; ++k) buf[b.offset + k] += out[src.offset + k];
    }
  }
}

void System::evaluate_outputs(double t, std::span<const double> x) {
  for (std::size_t i : order_) {
    gather_inputs(i);
    const Block& b = *blocks_[i];
    const StepContext c(t, t, 0.0, input_buffers_[i], b.input_ports());
    b.outputs(c, ConstStateView(x.subspan(state_offsets_[i], b.state_size()), b.state_segments()),
              OutputView(output_buffers_[i], b.output_ports()));
  }
}

void System::evaluate(double t, double step_start, double step_size, std::span<const double> x,
                      std::span<double> dx) {
  for (std::size_t i : order_) {
    gather_inputs(i);
    const Block& b = *blocks_[i];
    const StepContext c(t, step_start, step_size, input_buffers_[i], b.input_ports());
    b.outputs(c, ConstStateView(x.subspan(state_offsets_[i], b.state_size()), b.state_segments()),
              OutputView(output_buffers_[i], b.output_ports()));
  }
  for (std::size_t i : order_) {
    gather_inputs(i);
    const Block& b = *blocks_[i];
    const StepContext c(t, step_start, step_size, input_buffers_[i], b.input_ports());
    const std::size_t o = state_offsets_[i];
    b.derivatives(c, ConstStateView(x.subspan(o, b.state_size()), b.state_segments()),
                  StateView(dx.subspan(o, b.state_size()), b.state_segments()));
  }
}

bool System::has_events() const {
  return std::any_of(blocks_.begin(), blocks_.end(), [](const auto& b) { return b->has_events(); });
}

bool System::has_commit_step() const {
  return std::any_of(blocks_.begin(), blocks_.end(),
                     [](const auto& b) { return b->has_commit_step(); });
}

void System::commit_step(double t, double step_start, double step_size, std::span<const double> x) {
  // The committing blocks' inputs must describe the accepted state: refresh the outputs of the
  // blocks that feed them (not the committing blocks' own, which they do not read).
  std::vector<bool> refresh(blocks_.size(), false);
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    if (!blocks_[i]->has_commit_step()) continue;
    for (const auto& b : bindings_[i])
      for (const auto& src : b.sources)
        if (src.block != i && !blocks_[src.block]->has_commit_step()) refresh[src.block] = true;
  }
  for (std::size_t i : order_) {
    if (!refresh[i]) continue;
    gather_inputs(i);
    const Block& b = *blocks_[i];
    const StepContext c(t, t, 0.0, input_buffers_[i], b.input_ports());
    b.outputs(c, ConstStateView(x.subspan(state_offsets_[i], b.state_size()), b.state_segments()),
              OutputView(output_buffers_[i], b.output_ports()));
  }
  for (std::size_t i : order_) {
    Block& b = *blocks_[i];
    if (!b.has_commit_step()) continue;
    gather_inputs(i);
    const StepContext c(t, step_start, step_size, input_buffers_[i], b.input_ports());
    b.commit_step(c,
                  ConstStateView(x.subspan(state_offsets_[i], b.state_size()), b.state_segments()));
  }
}

EventResult System::after_step(double t, double step_start, double step_size,
                               std::vector<double>& x, bool& changed, bool& resized) {
  changed = false;
  resized = false;
  EventResult total;
  bool any_resized = false;
  std::vector<std::vector<std::vector<double>>> per_block(blocks_.size());
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    Block& b = *blocks_[i];
    if (!b.has_events()) continue;
    const auto& segs = b.state_segments();
    std::vector<std::vector<double>> parts;
    for (const auto& s : segs) {
      const double* p = x.data() + state_offsets_[i] + s.offset;
      parts.emplace_back(p, p + s.size);
    }
    StateBuffer buf(std::move(parts));
    gather_inputs(i);
    const StepContext c(t, step_start, step_size, input_buffers_[i], b.input_ports());
    EventResult r = b.after_step(c, buf);
    if (r.stop) {
      total.stop = true;
      total.message += (total.message.empty() ? "" : "; ") + b.name() + ": " + r.message;
    }
    if (!r.state_changed) continue;
    changed = true;
    std::vector<std::size_t> sizes;
    for (const auto& part : buf.segments()) sizes.push_back(part.size());
    bool this_resized = false;
    for (std::size_t k = 0; k < segs.size(); ++k) this_resized |= sizes[k] != segs[k].size;
    if (this_resized) {
      b.resize_segments(sizes);
      any_resized = true;
    }
    per_block[i] = std::move(buf.segments());
    if (!this_resized) {
      for (std::size_t k = 0; k < segs.size(); ++k)
        std::copy(per_block[i][k].begin(), per_block[i][k].end(),
                  x.begin() + static_cast<long>(state_offsets_[i] + segs[k].offset));
      per_block[i].clear();
    }
  }
  if (any_resized) {
    // Re-lay the whole vector: copy unchanged blocks from the old layout, new ones from buffers.
    std::vector<double> old = x;
    const std::vector<std::size_t> old_offsets = state_offsets_;
    layout();
    x.assign(state_size_, 0.0);
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      const Block& b = *blocks_[i];
      if (!per_block[i].empty()) {
        for (std::size_t k = 0; k < b.state_segments().size(); ++k)
          std::copy(
              per_block[i][k].begin(), per_block[i][k].end(),
              x.begin() + static_cast<long>(state_offsets_[i] + b.state_segments()[k].offset));
      } else {
        std::copy(old.begin() + static_cast<long>(old_offsets[i]),
                  old.begin() + static_cast<long>(old_offsets[i] + b.state_size()),
                  x.begin() + static_cast<long>(state_offsets_[i]));
      }
    }
    resized = true;
  }
  return total;
}

double System::stable_step_limit(std::string* reason, bool explicit_part_only) const {
  double limit = std::numeric_limits<double>::infinity();
  for (const auto& b : blocks_) {
    const double l = explicit_part_only ? b->explicit_part_step_limit() : b->stable_step_limit();
    if (l < limit) {
      limit = l;
      if (reason)
        *reason = b->name() + ": " +
                  (explicit_part_only ? b->explicit_part_step_reason() : b->stable_step_reason());
    }
  }
  return limit;
}

bool System::has_implicit_part() const {
  return std::any_of(blocks_.begin(), blocks_.end(),
                     [](const auto& b) { return b->has_implicit_part(); });
}

std::size_t System::implicit_bandwidth() const {
  std::size_t w = 0;
  for (const auto& b : blocks_)
    if (b->has_implicit_part()) w = std::max(w, b->implicit_bandwidth());
  return w;
}

void System::evaluate_implicit(double t, std::span<const double> x, std::span<double> dx) const {
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = *blocks_[i];
    const std::size_t o = state_offsets_[i];
    auto d = dx.subspan(o, b.state_size());
    if (!b.has_implicit_part()) {
      std::fill(d.begin(), d.end(), 0.0);
      continue;
    }
    b.implicit_derivatives(t, ConstStateView(x.subspan(o, b.state_size()), b.state_segments()),
                           StateView(d, b.state_segments()));
  }
}

void System::evaluate_explicit(double t, double step_start, double step_size,
                               std::span<const double> x, std::span<double> dx) {
  evaluate(t, step_start, step_size, x, dx);
  implicit_scratch_.resize(state_size_);
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = *blocks_[i];
    if (!b.has_implicit_part()) continue;
    const std::size_t o = state_offsets_[i], n = b.state_size();
    const std::span<double> fi(implicit_scratch_.data() + o, n);
    b.implicit_derivatives(t, ConstStateView(x.subspan(o, n), b.state_segments()),
                           StateView(fi, b.state_segments()));
    for (std::size_t k = 0; k < n; ++k) dx[o + k] -= fi[k];
  }
}

}  // namespace icesim::core
