#pragma once
// The ice field's contact pipeline: floes (convex polyhedra, structure-of-arrays states) against
// each other and against rigid hulls (triangle meshes). One evaluation poses the bodies, finds
// candidate pairs (uniform-grid broadphase over the floes' bounding spheres; hull bounding sphere,
// then the hull's triangle grid), runs the common plane on each pair (warm-started from the
// committed normal), applies the pair's contact law with its committed history, and sums forces
// per floe and per hull in a fixed order (the result does not depend on the thread count).
//
// Protocol inside a Runge-Kutta integrator (docs/contact.md, "The pipeline"):
//   evaluate()  at every trial stage, with dt_since_commit_s = t - t_step_start; never writes the
//               history, so it can be called any number of times per step;
//   commit()    once per accepted step, at the accepted state, with the step length: commits the
//               laws' histories and normals, drops pairs that separated, accumulates the panel
//               loads; it can also return the forces at that state (one-pass integrators).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/convex_polyhedron.hpp"
#include "core/huge_page_allocator.hpp"
#include "core/triangle_mesh.hpp"
#include "core/types.hpp"
#include "ice/broadphase.hpp"
#include "ice/common_plane.hpp"
#include "ice/contact_history.hpp"
#include "ice/contact_settings.hpp"
#include "ice/hull_contact_model.hpp"
#include "ice/verlet_list_broadphase.hpp"

namespace icesim::ice {

// Floe states, global frame: centre-of-mass position (m), orientation quaternion body -> global,
// velocity of the centre of mass (m/s), angular velocity (rad/s). All spans have the floe count.
struct FloeSoA {
  std::span<const double> x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz;
  std::size_t size() const { return x.size(); }
  core::Pose pose(std::size_t i) const {
    // Normalised: integrated quaternions drift slightly off unit length.
    return core::Pose{core::Vec3(x[i], y[i], z[i]),
                      core::Quat(qw[i], qx[i], qy[i], qz[i]).normalized()};
  }
  core::Twist twist(std::size_t i) const {
    return core::Twist{core::Vec3(vx[i], vy[i], vz[i]), core::Vec3(wx[i], wy[i], wz[i])};
  }
};

// Contact loads at one state. Per floe: force (N) and torque about the floe's centre of mass
// (N m), global frame. Per hull: wrench in the global frame, moment about the hull's
// pose.position.
struct ContactOutput {
  // In huge pages: at N = 100 000 the reduction writes them by floe id (core/huge_page_allocator).
  core::HugePageVector<double> fx, fy, fz, tx, ty, tz;
  std::vector<core::Wrench> hull_wrench;
  std::size_t floe_floe_contacts = 0;  // pairs in contact
  std::size_t floe_hull_contacts = 0;  // (floe, panel) pairs in contact
  std::size_t plastic_contacts = 0;    // contacts whose normal force is capped by s_c A_c
  std::size_t sliding_contacts = 0;
};

// Wall-clock split of the pipeline (seconds, summed over calls) for profiling.
struct ContactTimers {
  double pose_s = 0.0, broadphase_s = 0.0, narrowphase_s = 0.0, hull_s = 0.0, reduce_s = 0.0;
  std::uint64_t calls = 0, candidate_pairs = 0;
  // Candidate pairs kept apart by the motion bound alone (no separating-axis test).
  std::uint64_t pairs_apart_by_bound = 0;
};

class ContactPipeline {
 public:
  // Floe shapes in the body frame with the origin at the centre of mass; masses (kg) and inertia
  // tensors about the centre of mass (kg m^2, body frame). Throws core::InputError for
  // inconsistent sizes, non-positive masses or invalid settings.
  ContactPipeline(std::vector<core::ConvexPolyhedron> floe_shapes, std::vector<double> floe_mass_kg,
                  std::vector<core::Mat3> floe_inertia_kg_m2, ContactSettings settings,
                  int threads = 1);
  ~ContactPipeline();
  ContactPipeline(const ContactPipeline&) = delete;
  ContactPipeline& operator=(const ContactPipeline&) = delete;

  // A hull as a body-frame triangle mesh (normals into the water); returns its index. The hull is
  // kinematic for the pipeline (infinitely heavy): its pose and twist are inputs.
  std::size_t add_hull(core::TriangleMesh hull_body_frame_mesh);

  std::size_t floe_count() const { return shapes_.size(); }
  // Restricts contact to the listed floes (ascending ids; the ice field's active region,
  // docs/floes.md): the others are neither candidates nor touched, as if absent. Default: all.
  void set_active_floes(std::span<const std::uint32_t> ascending_ids);
  void set_all_floes_active();
  bool all_floes_active() const { return all_active_; }
  std::size_t hull_count() const { return hulls_.size(); }
  int threads() const { return threads_; }

  // Loads at a trial state; dt_since_commit_s is the time since the last committed state (0 at
  // the first stage of a step). Reuses the pipeline's workspaces (hence not const), never the
  // history. No allocation after warm-up unless the pair count grows.
  void evaluate(const FloeSoA& floes, std::span<const core::Pose> hull_poses,
                std::span<const core::Twist> hull_twists, double dt_since_commit_s,
                ContactOutput& out);

  // Once per accepted step, at the accepted state; step_s is the step just taken (the time since
  // the previous commit). Writes the loads at that state to `out` when given.
  void commit(const FloeSoA& floes, std::span<const core::Pose> hull_poses,
              std::span<const core::Twist> hull_twists, double step_s,
              ContactOutput* out = nullptr);

  // Loads of the last commit (the accepted state's).
  const ContactOutput& committed_output() const { return committed_; }
  const std::vector<PanelLoads>& panel_loads(std::size_t hull) const {
    return hulls_[hull].panel_loads();
  }
  const HullContactModel& hull(std::size_t h) const { return hulls_[h]; }
  // Committed pairs: floe-floe pairs (kept in (i, j) order beside the pair list) plus hull panels
  // (hash table).
  std::size_t history_size() const { return floe_history_.size() + history_.size(); }
  // Whether the pair loop prefetches each pair's partner floe (fields whose packed shape records
  // exceed a few MiB; tests).
  bool prefetches_partners() const { return prefetch_partners_; }
  const ContactHistory& hull_history() const { return history_; }

  // Largest stable explicit step (s) from the stiffest law and the lightest floe (against an equal
  // floe for ice-ice, against the immovable hull for ice-hull), times the safety factor; `reason`
  // receives the explanation.
  double stable_step_s(std::string* reason) const;

  // The floe's shape posed at state i (as the pipeline poses it) and the cold-start common plane
  // of floes i and j there (tests and diagnostics).
  void pose_floe(const FloeSoA& floes, std::size_t i, core::PosedPolyhedron& out) const;
  CommonPlaneResult probe_pair(const FloeSoA& floes, std::size_t i, std::size_t j) const;

  // Whether a shape is packed in the compact prism layout (from_prism's shapes, checked bit for
  // bit; PackedShape below): posing reads about a third less for it.
  static bool packs_as_prism(const core::ConvexPolyhedron& shape);

  const ContactTimers& timers() const { return timers_; }
  void reset_timers() { timers_ = {}; }

 private:
  // One resolved contact, to be reduced in order and optionally committed.
  struct PairResult {
    std::uint32_t a = 0, b = 0;  // floe ids (floe-floe) or hull id, floe id (hull: a = hull)
    std::uint32_t panel = kNoPanel;
    bool in_contact = false;
    core::Vec3 point = core::Vec3::Zero();
    core::Vec3 normal = core::Vec3::Zero();  // A -> B
    ContactForce force;                      // on A
    double slip_speed_m_s = 0.0;
  };
  // Separating-axis cache (a cheap rejection for candidate pairs that do not touch): for each
  // candidate pair of the last run, in (i, j) order, the axis that separated it (global frame).
  // The axis is a hint: a gap > 0 along any axis proves separation. With it a lower bound of the
  // gap along the axis (m): the test's gap when it was last computed, less the motion bounds of
  // both floes in every run since (0 until the test has run). A skip by the bound is a proof
  // too, so results do not depend on the cache.
  struct SeparatingAxis {
    std::uint32_t i = 0, j = 0;
    bool separated = false;
    core::Vec3 axis = core::Vec3::Zero();
    double gap_bound_m = 0.0;
  };
  // Gap along the global axis n between floes i and j (> 0: proven apart) from the body-frame
  // vertices and the poses: no posing of the full polyhedra.
  double gap_along(std::size_t i, std::size_t j, const core::Vec3& n) const;
  // Committed history of a floe-floe pair in contact at the last commit (A = floe i < j), kept in
  // (i, j) order: the candidate pairs come sorted the same way, so a merge join finds it (no
  // hashing, no stale sweep: commit rewrites the list from the contacts in pair order).
  struct FloePairHistory {
    std::uint32_t i = 0, j = 0;
    ContactHistoryState law;
    core::Vec3 normal = core::Vec3::Zero();  // last common-plane normal, i -> j (warm start)
  };
  // The body-frame data that posing and the separating-axis test read (vertices, face normals and
  // offsets, edge directions), packed floe after floe in one array in floe order: the floes are
  // neighbours in memory as they are in the pair list, instead of seven heap blocks per shape.
  // A prism (from_prism's layout, checked bit for bit) is packed without what it repeats: its ring
  // as (x, y) pairs (the z levels are in the head), its side normals as (x, y, offset) with z = +0:
  // about a third less to read per posing, which is memory traffic at N = 100 000. Every record
  // starts with the shape's scalars (centre x, y, z, bounding radius, prism z bottom and top), so
  // that posing and the separating-axis test never read the ConvexPolyhedron object itself: one
  // cache line fewer per floe and step at N = 100 000.
  enum PackedHead : std::size_t { kHeadCentre = 0, kHeadRadius = 3, kHeadZBottom, kHeadZTop };
  static constexpr std::size_t kPackedHead = kHeadZTop + 1;
  struct PackedShape {
    std::size_t offset = 0;  // into packed_
    int vertices = 0, faces = 0, edge_dirs = 0;
    int prism_sides = 0;        // > 0: the compact prism layout
    int shape_prism_sides = 0;  // the shape's prism_sides() (either layout)
  };
  // shapes_[i].transform_into(pose, out) from the packed copy: the same arithmetic, the same bits.
  void pose_packed(std::size_t i, const core::Pose& pose, core::PosedPolyhedron& out) const;
  struct Worker {
    core::PosedPolyhedron posed_a, posed_b;
    // Direct-mapped cache of posed floes (slot = id mod kPoseSlots), valid for one run: pairs come
    // sorted by i and the floes are Morton-ordered, so the partners j of nearby i recur and most
    // floes are posed once per run instead of once per pair. Posing is deterministic, so a cached
    // copy is bit-identical to a fresh one.
    static constexpr std::uint32_t kPoseSlots = 64;
    core::HugePageVector<core::PosedPolyhedron> pose_cache;
    std::vector<std::uint32_t> pose_id;
    std::vector<std::uint64_t> pose_run;
    std::uint64_t run = 0;
    std::uint64_t apart_by_bound = 0;  // pairs skipped by the motion bound (ContactTimers)
    std::vector<std::uint32_t> triangles, stamp;
    std::uint32_t stamp_value = 0;
    core::HugePageVector<PairResult> pair_results;  // this worker's floe-floe contacts, in order
    std::vector<PairResult> hull_results;           // this worker's hull contacts, floe order
    std::vector<CommonPlaneResult> panel_hits;      // one floe's touching hull panels
  };

  void run(const FloeSoA& floes, std::span<const core::Pose> hull_poses,
           std::span<const core::Twist> hull_twists, double dt_s, ContactOutput& out);
  // use_bounds: whether the cached axes' gap bounds hold (axes_consistent_ at the run's start).
  void narrow_range(double dt_s, bool use_bounds, std::size_t begin, std::size_t end, Worker& w);
  void hull_range(std::size_t hull, const core::Pose& pose, const core::Twist& twist, double dt_s,
                  std::size_t begin, std::size_t end, Worker& w);
  void parallel(std::size_t n, const std::function<void(std::size_t, std::size_t, Worker&)>& f);
  void worker_loop(std::size_t id);

  // The per-floe arrays a pair reads by floe id live in huge pages (core/huge_page_allocator).
  core::HugePageVector<core::ConvexPolyhedron> shapes_;
  core::HugePageVector<double> mass_kg_;
  std::vector<core::Mat3> inertia_;
  core::HugePageVector<double> radius_m_;  // bounding radius about the centre of mass
  core::HugePageVector<PackedShape> packed_shape_;
  core::HugePageVector<double> packed_;
  bool prefetch_partners_ = false;  // the pair loop prefetches partners (records beyond cache)
  ContactSettings settings_;
  std::vector<HullContactModel> hulls_;
  ContactHistory history_;                                                  // hull pairs
  core::HugePageVector<FloePairHistory> floe_history_, floe_history_next_;  // (i, j) order
  VerletListBroadphase broadphase_;        // the grid, reused while the floes stay within its skin
  std::vector<double> sx_, sy_, sz_, sr_;  // sphere SoA
  // Each active floe's pose (quaternion normalised once) and twist for this run, by floe id: a
  // pair reads its floes from two records instead of 13 scattered arrays, which is what keeps
  // the cost per floe-step flat at N = 100 000, where the states no longer fit in the caches.
  struct FloeKinematics {
    core::Pose pose;
    core::Twist twist;
  };
  core::HugePageVector<FloeKinematics> kinematics_;
  // Per floe, the motion bound from its pose in the run before to this run's
  // (support_motion_bound_m): what the separating-axis bounds lose per run. Every pair with a
  // cached axis had both floes active in the run before, so their recorded poses are that run's.
  core::HugePageVector<double> motion_m_;
  // Whether axes_prev_ was written by the run right before (its bounds then match motion_m_).
  bool axes_consistent_ = false;
  std::vector<CandidatePair> pairs_;
  // The separating axes of the last run's pairs, and this run's (one per pair).
  core::HugePageVector<SeparatingAxis> axes_prev_, axes_next_;
  core::HugePageVector<PairResult> results_;  // floe-floe contacts of the last run, in (i, j) order
  std::vector<std::uint32_t> hull_candidates_;
  bool all_active_ = true;
  std::vector<std::uint32_t> active_;     // ascending floe ids when !all_active_
  std::vector<PairResult> hull_results_;  // all hull contacts of the last run, in order
  std::vector<std::uint32_t> hull_of_result_;
  ContactOutput committed_;
  ContactTimers timers_;

  // A small persistent thread pool: jobs are contiguous index ranges, one per worker.
  int threads_ = 1;
  std::vector<Worker> workers_;
  std::vector<std::thread> pool_;
  std::mutex mutex_;
  std::condition_variable cv_, done_cv_;
  const std::function<void(std::size_t, std::size_t, Worker&)>* job_ = nullptr;
  std::size_t job_n_ = 0;
  std::uint64_t generation_ = 0;
  std::size_t pending_ = 0;
  bool stop_ = false;
};

}  // namespace icesim::ice
