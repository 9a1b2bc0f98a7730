#include "ice/contact_pipeline.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "ice/contact_kinematics.hpp"
#include "ice/support_motion_bound.hpp"

namespace icesim::ice {

using core::Vec3;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Below this many items a parallel pass costs more in wake-ups than it saves.
constexpr std::size_t kMinParallelItems = 256;

// A cached separating axis rejects a pair only with a gap above this (m): far above the round-off
// of the support values (1e-12 m at 1e4 m coordinates), so the full test decides every pair
// closer than that.
constexpr double kAxisMargin = 1e-9;
// A pair whose gap along its cached axis (as the test gap_along computed it), less the most its
// floes can have moved since, still exceeds this (m) is not tested again: the test would find a
// gap above kAxisMargin. The excess over the margin covers the round-off of the two tests'
// gaps and of the motion bounds (about ten ulps of the coordinates: 2e-10 m at 100 km) many
// times over. A skip is a proof, so the cache cannot change a result.
constexpr double kSkipAbove = kAxisMargin + 1e-6;

// The pair loop prefetches the partner floe of the pair this many places ahead (a few hundred ns
// of work per pair: enough to hide a memory access; 4 to 24 measured the same), this many cache
// lines of its packed record.
constexpr std::size_t kPrefetchPairs = 8;
constexpr int kPrefetchLines = 10;
// The packed array's padding past the last record, so that those lines stay inside it (doubles).
constexpr std::size_t kPrefetchPadDoubles = kPrefetchLines * 64 / sizeof(double);
// Prefetch only when the packed records exceed this (bytes): smaller fields stay in cache.
constexpr std::size_t kPrefetchAboveBytes = std::size_t{4} << 20;

}  // namespace

ContactPipeline::ContactPipeline(std::vector<core::ConvexPolyhedron> floe_shapes,
                                 std::vector<double> floe_mass_kg,
                                 std::vector<core::Mat3> floe_inertia_kg_m2,
                                 ContactSettings settings, int threads)
    : shapes_(std::make_move_iterator(floe_shapes.begin()),
              std::make_move_iterator(floe_shapes.end())),
      mass_kg_(floe_mass_kg.begin(), floe_mass_kg.end()),
      inertia_(std::move(floe_inertia_kg_m2)),
      settings_(std::move(settings)),
      // Small at first so that lookups stay in cache; it grows with the contacts, not the floes.
      history_(1024),
      threads_(std::max(1, threads)) {
  const std::size_t n = shapes_.size();
  if (mass_kg_.size() != n || inertia_.size() != n) {
    throw core::InputError("contact: expected one mass and one inertia per floe shape, got " +
                           std::to_string(n) + " shapes, " + std::to_string(mass_kg_.size()) +
                           " masses, " + std::to_string(inertia_.size()) + " inertias");
  }
  if (n >= 0x7fffffffu) throw core::InputError("contact: too many floes");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(mass_kg_[i] > 0.0) || !std::isfinite(mass_kg_[i])) {
      throw core::InputError("contact: floe " + std::to_string(i) +
                             " mass: expected a positive number, got " +
                             std::to_string(mass_kg_[i]));
    }
  }
  settings_.validate();
  radius_m_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double r = 0.0;  // about the centre of mass (the body origin), not the vertex mean
    for (const Vec3& v : shapes_[i].vertices()) r = std::max(r, v.norm());
    radius_m_[i] = r;
  }
  packed_shape_.resize(n);
  std::size_t packed_size = 0;
  for (const core::ConvexPolyhedron& sh : shapes_) {
    const std::size_t m = static_cast<std::size_t>(std::max(sh.prism_sides(), 0));
    packed_size += kPackedHead;
    packed_size += packs_as_prism(sh) ? 2 * m + 8 + 3 * m  // ring, faces
                                      : 3 * sh.num_vertices() + 4 * sh.num_faces();
    packed_size += 3 * sh.edge_directions().size();
  }
  packed_.reserve(packed_size + kPrefetchPadDoubles);
  for (std::size_t i = 0; i < n; ++i) {
    const core::ConvexPolyhedron& sh = shapes_[i];
    PackedShape& ps = packed_shape_[i];
    ps.offset = packed_.size();
    ps.vertices = sh.num_vertices();
    ps.faces = sh.num_faces();
    ps.edge_dirs = static_cast<int>(sh.edge_directions().size());
    ps.shape_prism_sides = sh.prism_sides();
    // The head, in PackedHead order.
    packed_.insert(packed_.end(),
                   {sh.centre().x(), sh.centre().y(), sh.centre().z(), sh.bounding_radius_m(),
                    sh.prism_z_bottom_m(), sh.prism_z_top_m()});
    const auto put = [&](const Vec3& v) { packed_.insert(packed_.end(), {v.x(), v.y(), v.z()}); };
    if (packs_as_prism(sh)) {
      const int m = sh.prism_sides();
      ps.prism_sides = m;
      for (int k = 0; k < m; ++k)
        packed_.insert(packed_.end(), {sh.vertices()[k].x(), sh.vertices()[k].y()});
      for (int f = 0; f < 2; ++f) {  // bottom and top: (0, 0, -1) is stored with its -0s
        put(sh.face_normals()[f]);
        packed_.push_back(sh.face_offsets()[f]);
      }
      for (int f = 2; f < ps.faces; ++f)
        packed_.insert(packed_.end(),
                       {sh.face_normals()[f].x(), sh.face_normals()[f].y(), sh.face_offsets()[f]});
    } else {
      for (const Vec3& v : sh.vertices()) put(v);
      for (int f = 0; f < ps.faces; ++f) {
        put(sh.face_normals()[f]);
        packed_.push_back(sh.face_offsets()[f]);
      }
    }
    for (const Vec3& e : sh.edge_directions()) put(e);
  }
  prefetch_partners_ = sizeof(double) * packed_.size() > kPrefetchAboveBytes;
  // Padding, so that the prefetch's fixed line count from the last records' starts stays inside
  // the array.
  packed_.resize(packed_.size() + kPrefetchPadDoubles, 0.0);
  sx_.resize(n);
  sy_.resize(n);
  sz_.resize(n);
  sr_.resize(n);
  kinematics_.resize(n);
  motion_m_.resize(n);
  workers_.resize(static_cast<std::size_t>(threads_));
  for (int t = 1; t < threads_; ++t)
    pool_.emplace_back([this, t] { worker_loop(static_cast<std::size_t>(t)); });
}

ContactPipeline::~ContactPipeline() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& t : pool_) t.join();
}

std::size_t ContactPipeline::add_hull(core::TriangleMesh mesh) {
  hulls_.emplace_back(std::move(mesh));
  const std::size_t nt = hulls_.back().triangle_count();
  for (Worker& w : workers_) {
    if (w.stamp.size() < nt) {
      w.stamp.assign(nt, 0);
      w.stamp_value = 0;
    }
  }
  return hulls_.size() - 1;
}

// A prism's body-frame data as from_prism makes it, bit for bit (the compact packed layout
// rebuilds exactly these values): bottom ring k and top ring n + k at the same (x, y) and at the
// two z levels, bottom and top faces first, then the side faces with a normal z of +0.
bool ContactPipeline::packs_as_prism(const core::ConvexPolyhedron& shape) {
  const int m = shape.prism_sides();
  if (m <= 0 || shape.num_vertices() != 2 * m || shape.num_faces() != m + 2) return false;
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  const auto& v = shape.vertices();
  for (int k = 0; k < m; ++k) {
    if (!same(v[k].z(), shape.prism_z_bottom_m()) || !same(v[m + k].z(), shape.prism_z_top_m()) ||
        !same(v[m + k].x(), v[k].x()) || !same(v[m + k].y(), v[k].y()))
      return false;
  }
  for (int f = 2; f < m + 2; ++f)
    if (!same(shape.face_normals()[f].z(), 0.0)) return false;
  return true;
}

void ContactPipeline::pose_packed(std::size_t i, const core::Pose& pose,
                                  core::PosedPolyhedron& out) const {
  // Mirrors core::ConvexPolyhedron::transform_into expression for expression (bit-identical).
  // The shape object itself is not read (only its address kept, for a general polyhedron's
  // edges): its scalars are the packed record's head.
  const PackedShape& ps = packed_shape_[i];
  const double* d = packed_.data() + ps.offset;
  const Vec3 centre(d[kHeadCentre], d[kHeadCentre + 1], d[kHeadCentre + 2]);
  const double radius = d[kHeadRadius], z_bottom = d[kHeadZBottom], z_top = d[kHeadZTop];
  d += kPackedHead;
  const core::Mat3 r = pose.orientation.toRotationMatrix();
  const Vec3& t = pose.position;
  out.shape = &shapes_[i];
  out.num_vertices = ps.vertices;
  out.num_faces = ps.faces;
  out.num_edge_dirs = ps.edge_dirs;
  const auto vertex = [&](int k, double x, double y, double z) {
    const Vec3 g = r * Vec3(x, y, z) + t;
    out.x[k] = g.x();
    out.y[k] = g.y();
    out.z[k] = g.z();
  };
  const auto face = [&](int f, double x, double y, double z, double offset) {
    out.face_normal[f] = r * Vec3(x, y, z);
    out.face_offset[f] = offset + out.face_normal[f].dot(t);  // n.(R v + t)
  };
  if (const int m = ps.prism_sides; m > 0) {
    // The same vertex and normal values as the full layout's, so the same bits.
    for (int k = 0; k < m; ++k, d += 2) {
      vertex(k, d[0], d[1], z_bottom);
      vertex(m + k, d[0], d[1], z_top);
    }
    for (int f = 0; f < 2; ++f, d += 4) face(f, d[0], d[1], d[2], d[3]);
    for (int f = 2; f < ps.faces; ++f, d += 3) face(f, d[0], d[1], 0.0, d[2]);
  } else {
    for (int k = 0; k < ps.vertices; ++k, d += 3) vertex(k, d[0], d[1], d[2]);
    for (int f = 0; f < ps.faces; ++f, d += 4) face(f, d[0], d[1], d[2], d[3]);
  }
  for (int e = 0; e < ps.edge_dirs; ++e, d += 3) out.edge_dir[e] = r * Vec3(d[0], d[1], d[2]);
  out.centre = r * centre + t;
  out.radius_m = radius;
  const int sides = ps.shape_prism_sides;
  out.ring_vertices = sides > 0 ? sides : out.num_vertices;
  out.prism_sides = sides;
  out.extrude = sides > 0 ? Vec3(r.col(2) * (z_top - z_bottom)) : Vec3::Zero();
}

void ContactPipeline::pose_floe(const FloeSoA& floes, std::size_t i,
                                core::PosedPolyhedron& out) const {
  pose_packed(i, floes.pose(i), out);
}

CommonPlaneResult ContactPipeline::probe_pair(const FloeSoA& floes, std::size_t i,
                                              std::size_t j) const {
  core::PosedPolyhedron a, b;
  pose_floe(floes, i, a);
  pose_floe(floes, j, b);
  return common_plane(a, b);
}

void ContactPipeline::parallel(std::size_t n,
                               const std::function<void(std::size_t, std::size_t, Worker&)>& f) {
  if (threads_ == 1 || n < kMinParallelItems) {
    f(0, n, workers_[0]);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    job_n_ = n;
    pending_ = static_cast<std::size_t>(threads_ - 1);
    ++generation_;
  }
  cv_.notify_all();
  f(0, n / static_cast<std::size_t>(threads_), workers_[0]);  // chunk 0 on this thread
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

void ContactPipeline::worker_loop(std::size_t id) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(std::size_t, std::size_t, Worker&)>* job;
    std::size_t n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      n = job_n_;
    }
    const std::size_t t = static_cast<std::size_t>(threads_);
    (*job)(n * id / t, n * (id + 1) / t, workers_[id]);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_cv_.notify_one();
  }
}

double ContactPipeline::gap_along(std::size_t i, std::size_t j, const Vec3& n) const {
  // Support of a posed convex body along n: c . n + max_v v . (R^T n) over its body-frame
  // vertices (the support function commutes with the rigid motion).
  const auto support = [&](std::size_t k, const Vec3& d) {
    const core::Pose& pose = kinematics_[k].pose;  // normalised, as the posing uses it
    const core::Quat& q = pose.orientation;
    const Vec3 db = q.conjugate() * d;
    const PackedShape& ps = packed_shape_[k];
    const double* head = packed_.data() + ps.offset;
    const double* v = head + kPackedHead;
    double m = -1e300;
    if (const int ring = ps.shape_prism_sides; ring > 0) {
      // A prism: the bottom ring's horizontal support plus the better of the two z levels. The
      // ring is (x, y) pairs in the compact layout, (x, y, z) triples in the full one.
      const int stride = ps.prism_sides > 0 ? 2 : 3;
      for (int i = 0; i < ring; ++i, v += stride) m = std::max(m, v[0] * db.x() + v[1] * db.y());
      m += std::max(head[kHeadZBottom] * db.z(), head[kHeadZTop] * db.z());
    } else {
      for (int i = 0; i < ps.vertices; ++i, v += 3) m = std::max(m, Vec3(v[0], v[1], v[2]).dot(db));
    }
    return pose.position.dot(d) + m;
  };
  return -support(j, -n) - support(i, n);  // min_B n.b - max_A n.a
}

void ContactPipeline::narrow_range(double dt_s, bool use_bounds, std::size_t begin, std::size_t end,
                                   Worker& w) {
  std::uint32_t posed_i = std::numeric_limits<std::uint32_t>::max();
  core::Pose pose_a, pose_b;
  core::Twist twist_a, twist_b;
  w.pair_results.clear();
  if (w.pose_cache.empty()) {
    w.pose_cache.resize(Worker::kPoseSlots);
    w.pose_id.assign(Worker::kPoseSlots, 0);
    w.pose_run.assign(Worker::kPoseSlots, 0);
  }
  ++w.run;  // the states changed since the last run: every cached pose is stale
  const auto posed = [&](std::uint32_t id, const core::Pose& pose) -> const core::PosedPolyhedron& {
    const std::uint32_t slot = id % Worker::kPoseSlots;
    if (w.pose_run[slot] != w.run || w.pose_id[slot] != id) {
      pose_packed(id, pose, w.pose_cache[slot]);
      w.pose_run[slot] = w.run;
      w.pose_id[slot] = id;
    }
    return w.pose_cache[slot];
  };
  const core::PosedPolyhedron* posed_a = nullptr;
  // Cursor into the last run's (i, j)-sorted axes: a merge join, no hashing.
  const auto before = [](const SeparatingAxis& s, const CandidatePair& p) {
    return s.i < p.i || (s.i == p.i && s.j < p.j);
  };
  auto prev = begin < end
                  ? std::lower_bound(axes_prev_.begin(), axes_prev_.end(), pairs_[begin], before)
                  : axes_prev_.end();
  const auto hist_before = [](const FloePairHistory& h, const CandidatePair& p) {
    return h.i < p.i || (h.i == p.i && h.j < p.j);
  };
  auto hist = begin < end ? std::lower_bound(floe_history_.begin(), floe_history_.end(),
                                             pairs_[begin], hist_before)
                          : floe_history_.end();
  for (std::size_t k = begin; k < end; ++k) {
    // Software prefetch of the partner floe j of the pair kPrefetchPairs ahead: its packed record
    // and its kinematics record. The partners are scattered (neighbours in the next rows of the
    // Morton order), not a stream the hardware prefetcher follows, and at N = 100 000 their data
    // comes from memory: 7 % of the step there, nothing at N = 1000. Written here, not as a
    // function: GCC finds such a function pure (prefetches are not side effects) and drops the
    // call. A fixed number of lines from the record's start, not a loop to its end, whose exit
    // (record size and alignment) would be mispredicted; ten lines hold a heptagonal prism's
    // record (8 to 12 measured the same at N = 98 599, 6 slower). Only for fields whose records
    // do not fit in cache (prefetch_partners_): at N = 1000 the instructions cost 1 %.
    if (prefetch_partners_) {
      if (k + kPrefetchPairs < end) {
        const std::uint32_t j = pairs_[k + kPrefetchPairs].j;
        const auto* rec = reinterpret_cast<const char*>(packed_.data() + packed_shape_[j].offset);
        for (int l = 0; l < kPrefetchLines; ++l) __builtin_prefetch(rec + 64 * l);
        const auto* kin = reinterpret_cast<const char*>(&kinematics_[j]);
        __builtin_prefetch(kin);  // the pose lies in these two lines
        __builtin_prefetch(kin + 64);
        __builtin_prefetch(&mass_kg_[j]);
        __builtin_prefetch(&radius_m_[j]);
      }
      if (k + 2 * kPrefetchPairs < end)  // the record's address, read above
        __builtin_prefetch(&packed_shape_[pairs_[k + 2 * kPrefetchPairs].j]);
    }
    const CandidatePair& p = pairs_[k];
    SeparatingAxis& next = axes_next_[k];
    next = SeparatingAxis{p.i, p.j, false, Vec3::Zero()};
    while (prev != axes_prev_.end() && before(*prev, p)) ++prev;
    if (prev != axes_prev_.end() && prev->i == p.i && prev->j == p.j && prev->separated) {
      // Still apart along last run's axis: proven by the bound when the floes cannot have closed
      // the gap since it was computed (only their motion bounds read, no shape or pose), else
      // by the test itself. Either way the pair is skipped exactly when the test alone would
      // skip it.
      const double bound = prev->gap_bound_m - (motion_m_[p.i] + motion_m_[p.j]);
      if (use_bounds && bound > kSkipAbove) {
        ++w.apart_by_bound;
        next.separated = true;
        next.axis = prev->axis;
        next.gap_bound_m = bound;
        continue;
      }
      const double gap = gap_along(p.i, p.j, prev->axis);
      if (gap > kAxisMargin) {
        next.separated = true;
        next.axis = prev->axis;
        next.gap_bound_m = gap;
        continue;
      }
    }
    if (p.i != posed_i) {  // pairs are sorted by i: each A is posed once per run
      posed_i = p.i;
      pose_a = kinematics_[p.i].pose;
      twist_a = kinematics_[p.i].twist;
      posed_a = &posed(p.i, pose_a);
    }
    pose_b = kinematics_[p.j].pose;
    const core::PosedPolyhedron* posed_b = &w.posed_b;
    if (p.j % Worker::kPoseSlots != p.i % Worker::kPoseSlots) {
      posed_b = &posed(p.j, pose_b);
    } else {  // would evict A
      pose_packed(p.j, pose_b, w.posed_b);
    }
    while (hist != floe_history_.end() && hist_before(*hist, p)) ++hist;
    const FloePairHistory* rec =
        hist != floe_history_.end() && hist->i == p.i && hist->j == p.j ? &*hist : nullptr;
    const Vec3* warm = rec != nullptr ? &rec->normal : nullptr;
    const CommonPlaneResult cp = common_plane(*posed_a, *posed_b, warm);
    if (!cp.in_contact || !(cp.depth_m > 0.0)) {
      if (cp.depth_m < 0.0) {  // a separating axis: test it first next time
        // No bound yet (0): the search's gap along a face normal comes from the face's offset,
        // which may lie below the vertices by the shape's construction tolerance, so the bound
        // starts from the test's own gap at the next run.
        next.separated = true;
        next.axis = cp.normal;
      }
      continue;
    }
    twist_b = kinematics_[p.j].twist;
    const BodyState a{&pose_a, &twist_a, mass_kg_[p.i], radius_m_[p.i]};
    const BodyState b{&pose_b, &twist_b, mass_kg_[p.j], radius_m_[p.j]};
    const ContactKinematics kin = contact_kinematics(cp, a, b, dt_s);
    const ContactHistoryState h = rec != nullptr ? rec->law : ContactHistoryState{};
    PairResult& r = w.pair_results.emplace_back();
    r.a = p.i;
    r.b = p.j;
    r.panel = kNoPanel;
    r.force = evaluate_contact(settings_.ice_ice, kin, h);
    r.in_contact = true;
    r.point = cp.point;
    r.normal = cp.normal;
    const Vec3& v = kin.relative_velocity_m_s;
    r.slip_speed_m_s = (v - cp.normal.dot(v) * cp.normal).norm();
  }
}

void ContactPipeline::hull_range(std::size_t h, const core::Pose& pose, const core::Twist& twist,
                                 double dt_s, std::size_t begin, std::size_t end, Worker& w) {
  const HullContactModel& hull = hulls_[h];
  const auto hull_id = static_cast<std::uint32_t>(shapes_.size() + h);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const BodyState hull_body{&pose, &twist, kInf, kInf};
  w.hull_results.clear();
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t i = hull_candidates_[k];
    const core::Pose& floe_pose = kinematics_[i].pose;
    const core::Twist& floe_twist = kinematics_[i].twist;
    // The floe's bounding box in the hull frame (a cube around its sphere) selects the panels.
    const Vec3 c = pose.to_body(floe_pose.position);
    const Vec3 r = Vec3::Constant(radius_m_[i]);
    w.triangles.clear();
    hull.query(c - r, c + r, w.triangles, w.stamp, ++w.stamp_value);
    if (w.triangles.empty()) continue;
    pose_packed(i, floe_pose, w.posed_b);
    const BodyState floe_body{&floe_pose, &floe_twist, mass_kg_[i], radius_m_[i]};
    // First the panels this floe touches, then the laws: each panel's spring gets its share of
    // the floe's contact area, A_i / sum A, so that the floe meets one stiffness k however finely
    // the hull is meshed (the stable step assumes one; N coplanar panels at k each would make it
    // N k). With no area (an edge or vertex touching) the panels share equally.
    w.panel_hits.clear();
    double area_sum = 0.0;
    for (const std::uint32_t t : w.triangles) {
      const CommonPlaneResult cp = common_plane_triangle(
          pose.to_global(hull.vertex(t, 0)), pose.to_global(hull.vertex(t, 1)),
          pose.to_global(hull.vertex(t, 2)), static_cast<int>(t), w.posed_b);
      if (!cp.in_contact || !(cp.depth_m > 0.0)) continue;
      w.panel_hits.push_back(cp);
      area_sum += cp.area_m2;
    }
    for (const CommonPlaneResult& cp : w.panel_hits) {
      const auto t = static_cast<std::uint32_t>(cp.panel);
      // History is stored for A = the floe (the key's low id); here A is the hull: flip.
      const ContactRecord* rec = history_.find(make_pair_key(i, hull_id, t));
      ContactHistoryState hs;
      if (rec != nullptr) {
        hs = rec->law;
        hs.tangential_force_n = -hs.tangential_force_n;
      }
      ContactKinematics kin = contact_kinematics(cp, hull_body, floe_body, dt_s);
      kin.stiffness_share =
          area_sum > 0.0 ? cp.area_m2 / area_sum : 1.0 / static_cast<double>(w.panel_hits.size());
      PairResult res;
      res.a = static_cast<std::uint32_t>(h);
      res.b = i;
      res.panel = t;
      res.in_contact = true;
      res.point = cp.point;
      res.normal = cp.normal;
      res.force = evaluate_contact(settings_.ice_hull, kin, hs);
      const Vec3& v = kin.relative_velocity_m_s;
      res.slip_speed_m_s = (v - cp.normal.dot(v) * cp.normal).norm();
      w.hull_results.push_back(res);
    }
  }
}

void ContactPipeline::run(const FloeSoA& floes, std::span<const core::Pose> hull_poses,
                          std::span<const core::Twist> hull_twists, double dt_s,
                          ContactOutput& out) {
  const std::size_t n = shapes_.size();
  if (floes.size() != n) {
    throw core::RunError("contact: expected states of " + std::to_string(n) + " floes, got " +
                         std::to_string(floes.size()));
  }
  if (hull_poses.size() != hulls_.size() || hull_twists.size() != hulls_.size()) {
    throw core::RunError("contact: expected poses and twists of " + std::to_string(hulls_.size()) +
                         " hulls");
  }
  ++timers_.calls;
  auto t0 = Clock::now();
  for (auto* v : {&out.fx, &out.fy, &out.fz, &out.tx, &out.ty, &out.tz}) v->assign(n, 0.0);
  out.hull_wrench.assign(hulls_.size(), core::Wrench{});
  out.floe_floe_contacts = out.floe_hull_contacts = out.plastic_contacts = out.sliding_contacts = 0;

  // Spheres about the centres of mass, of the active floes only (slot k holds floe id_of(k)).
  const std::size_t m = all_active_ ? n : active_.size();
  const auto id_of = [&](std::size_t k) { return all_active_ ? k : std::size_t{active_[k]}; };
  // The cached axes' bounds hold for the kinematics of the run that wrote them: if a run stops
  // (throws) between the poses below and the axes' swap, the next run does not use them.
  const bool use_bounds = axes_consistent_;
  axes_consistent_ = false;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = id_of(k);
    sx_[k] = floes.x[i];
    sy_[k] = floes.y[i];
    sz_[k] = floes.z[i];
    sr_[k] = radius_m_[i];
    const FloeKinematics now{floes.pose(i), floes.twist(i)};
    motion_m_[i] = support_motion_bound_m(kinematics_[i].pose, now.pose, radius_m_[i]);
    kinematics_[i] = now;
  }
  timers_.pose_s += seconds_since(t0);
  t0 = Clock::now();
  const auto head = [m](std::vector<double>& v) { return std::span<const double>(v.data(), m); };
  broadphase_.find_pairs(SphereSet{head(sx_), head(sy_), head(sz_), head(sr_)}, pairs_);
  if (!all_active_) {
    // Slots -> floe ids; the ids ascend with the slots, so the (i, j) order is kept.
    for (CandidatePair& p : pairs_) {
      p.i = active_[p.i];
      p.j = active_[p.j];
    }
  }
  timers_.candidate_pairs += pairs_.size();
  timers_.broadphase_s += seconds_since(t0);

  t0 = Clock::now();
  axes_next_.resize(pairs_.size());
  parallel(pairs_.size(), [&](std::size_t b, std::size_t e, Worker& w) {
    narrow_range(dt_s, use_bounds, b, e, w);
  });
  axes_prev_.swap(axes_next_);
  axes_consistent_ = true;
  for (Worker& w : workers_) {
    timers_.pairs_apart_by_bound += w.apart_by_bound;
    w.apart_by_bound = 0;
  }
  // Only contacts are kept; workers hold contiguous pair ranges, so concatenating their lists in
  // worker order keeps the (i, j) order. One worker's list is taken whole (a swap, not a copy of
  // some hundred kilobytes per run); the worker clears what it gets back at its next range.
  const std::size_t pair_workers =
      threads_ == 1 || pairs_.size() < kMinParallelItems ? 1 : static_cast<std::size_t>(threads_);
  if (pair_workers == 1) {
    results_.swap(workers_[0].pair_results);
  } else {
    results_.clear();
    for (std::size_t wi = 0; wi < pair_workers; ++wi)
      results_.insert(results_.end(), workers_[wi].pair_results.begin(),
                      workers_[wi].pair_results.end());
  }
  timers_.narrowphase_s += seconds_since(t0);

  t0 = Clock::now();
  hull_results_.clear();
  hull_of_result_.clear();
  for (std::size_t h = 0; h < hulls_.size(); ++h) {
    const HullContactModel& hull = hulls_[h];
    const Vec3 hc = hull_poses[h].to_global(hull.sphere_centre_body_m());
    hull_candidates_.clear();
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = id_of(k);
      const double rr = hull.sphere_radius_m() + radius_m_[i];
      const double dx = floes.x[i] - hc.x(), dy = floes.y[i] - hc.y(), dz = floes.z[i] - hc.z();
      if (dx * dx + dy * dy + dz * dz <= rr * rr)
        hull_candidates_.push_back(static_cast<std::uint32_t>(i));
    }
    parallel(hull_candidates_.size(), [&](std::size_t b, std::size_t e, Worker& w) {
      hull_range(h, hull_poses[h], hull_twists[h], dt_s, b, e, w);
    });
    // Workers hold contiguous candidate ranges: concatenated in worker order, floe order.
    const std::size_t used = threads_ == 1 || hull_candidates_.size() < kMinParallelItems
                                 ? 1
                                 : static_cast<std::size_t>(threads_);
    for (std::size_t wi = 0; wi < used; ++wi) {
      for (const PairResult& r : workers_[wi].hull_results) {
        hull_results_.push_back(r);
        hull_of_result_.push_back(static_cast<std::uint32_t>(h));
      }
    }
  }
  timers_.hull_s += seconds_since(t0);

  // Reduction in a fixed order (pairs sorted by (i, j), then hulls, floes, panels).
  t0 = Clock::now();
  auto add = [&](std::uint32_t i, const Vec3& f, const Vec3& point, const Vec3& extra_torque) {
    const Vec3 arm(point.x() - floes.x[i], point.y() - floes.y[i], point.z() - floes.z[i]);
    const Vec3 m = arm.cross(f) + extra_torque;
    out.fx[i] += f.x();
    out.fy[i] += f.y();
    out.fz[i] += f.z();
    out.tx[i] += m.x();
    out.ty[i] += m.y();
    out.tz[i] += m.z();
  };
  for (const PairResult& r : results_) {
    ++out.floe_floe_contacts;
    out.plastic_contacts += r.force.plastic ? 1 : 0;
    out.sliding_contacts += r.force.sliding ? 1 : 0;
    add(r.a, r.force.force_on_a_n, r.point, r.force.torque_on_a_nm);
    add(r.b, -r.force.force_on_a_n, r.point, -r.force.torque_on_a_nm);
  }
  for (const PairResult& r : hull_results_) {
    ++out.floe_hull_contacts;
    out.plastic_contacts += r.force.plastic ? 1 : 0;
    out.sliding_contacts += r.force.sliding ? 1 : 0;
    core::Wrench w =
        core::Wrench::of_force_at(r.force.force_on_a_n, r.point, hull_poses[r.a].position);
    w.moment += r.force.torque_on_a_nm;
    out.hull_wrench[r.a] += w;
    add(r.b, -r.force.force_on_a_n, r.point, -r.force.torque_on_a_nm);
  }
  timers_.reduce_s += seconds_since(t0);
}

void ContactPipeline::set_active_floes(std::span<const std::uint32_t> ascending_ids) {
  for (std::size_t k = 0; k < ascending_ids.size(); ++k) {
    if (ascending_ids[k] >= shapes_.size() || (k > 0 && ascending_ids[k] <= ascending_ids[k - 1]))
      throw core::RunError("contact: active floe ids must ascend and be below the floe count");
  }
  // The broadphase's slots are the active floes in order: another set gives them other floes.
  if (all_active_ ||
      !std::equal(active_.begin(), active_.end(), ascending_ids.begin(), ascending_ids.end()))
    broadphase_.invalidate();
  all_active_ = false;
  active_.assign(ascending_ids.begin(), ascending_ids.end());
}

void ContactPipeline::set_all_floes_active() {
  if (!all_active_) broadphase_.invalidate();
  all_active_ = true;
  active_.clear();
}

void ContactPipeline::evaluate(const FloeSoA& floes, std::span<const core::Pose> hull_poses,
                               std::span<const core::Twist> hull_twists, double dt_since_commit_s,
                               ContactOutput& out) {
  run(floes, hull_poses, hull_twists, dt_since_commit_s, out);
}

void ContactPipeline::commit(const FloeSoA& floes, std::span<const core::Pose> hull_poses,
                             std::span<const core::Twist> hull_twists, double step_s,
                             ContactOutput* out) {
  run(floes, hull_poses, hull_twists, step_s, committed_);
  history_.begin_step();
  // Floe pairs: results_ is in (i, j) order, so the new list comes out sorted; pairs that did
  // not touch are simply not carried over.
  floe_history_next_.clear();
  for (const PairResult& r : results_) {
    FloePairHistory& rec = floe_history_next_.emplace_back();
    rec.i = r.a;  // a < b: A = the low id
    rec.j = r.b;
    commit_history(rec.law, r.force);
    rec.normal = r.normal;
  }
  floe_history_.swap(floe_history_next_);
  const auto n = static_cast<std::uint32_t>(shapes_.size());
  for (const PairResult& r : hull_results_) {
    // Stored for A = the floe (low id): the hull's vectors flip.
    ContactRecord& rec = history_.find_or_insert(make_pair_key(r.b, n + r.a, r.panel));
    rec.law.tangential_force_n = -r.force.next.tangential_force_n;
    rec.law.max_depth_m = r.force.next.max_depth_m;
    rec.law.plastic_overlap_m = r.force.next.plastic_overlap_m;
    rec.normal = -r.normal;
    rec.has_normal = true;
    PanelLoads& p = hulls_[r.a].panel_loads()[r.panel];
    const double ft = r.force.tangential_force_n.norm();
    p.normal_impulse_n_s += r.force.normal_force_n * step_s;
    p.tangential_impulse_n_s += ft * step_s;
    p.impulse_n_s += r.force.force_on_a_n * step_s;
    p.shear_work_j += ft * r.slip_speed_m_s * step_s;  // Archard: W = |Ft| * sliding distance
    p.peak_normal_force_n = std::max(p.peak_normal_force_n, r.force.normal_force_n);
    ++p.contact_steps;
  }
  history_.drop_stale();
  if (out != nullptr) *out = committed_;
}

double ContactPipeline::stable_step_s(std::string* reason) const {
  if (shapes_.empty()) {
    if (reason != nullptr) *reason = "no floes";
    return std::numeric_limits<double>::infinity();
  }
  const double r_min = *std::min_element(radius_m_.begin(), radius_m_.end());
  // Hertz stiffness grows with depth: evaluate it at 1 % of the smallest floe radius.
  const double d_ref = 0.01 * r_min;
  auto damping = [](const ContactLaw& law, double k, double effective_mass_kg) {
    const auto* vep = std::get_if<ViscoelasticPlasticLaw>(&law);
    return vep != nullptr ? vep->params.normal_damping_for(k, effective_mass_kg, 1.0) : 0.0;
  };
  // Every floe as the lighter body of a pair: m_eff >= m_i / 2 against another floe and m_i
  // against the immovable hull. A contact area cannot exceed half the smaller body's surface
  // area (a convex body's plane section lies inside its projection, whose area is at most half
  // the surface: Cauchy's projection formula), which bounds an area-scaled stiffness. For laws
  // with a fixed stiffness this is the lightest floe.
  double dt = std::numeric_limits<double>::infinity();
  std::ostringstream why;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const double m = mass_kg_[i];
    const double a_max = 0.5 * shapes_[i].surface_area_m2();
    const double k_ii = max_normal_stiffness_n_m(settings_.ice_ice, 0.5 * r_min, d_ref, a_max);
    const double dt_i = stable_time_step_s(k_ii, m, damping(settings_.ice_ice, k_ii, 0.5 * m),
                                           settings_.stable_step);
    if (dt_i < dt) {
      dt = dt_i;
      why.str("");
      why << "ice-ice contact (" << law_name(settings_.ice_ice) << ", stiffness " << k_ii
          << " N/m) on floe " << i << " (" << m << " kg)";
    }
    if (hulls_.empty()) continue;
    const double k_ih = max_normal_stiffness_n_m(settings_.ice_hull, r_min, d_ref, a_max);
    const double dt_h = settings_.stable_step.safety_factor *
                        critical_time_step_s(k_ih, m, damping(settings_.ice_hull, k_ih, m));
    if (dt_h < dt) {
      dt = dt_h;
      why.str("");
      why << "ice-hull contact (" << law_name(settings_.ice_hull) << ", stiffness " << k_ih
          << " N/m) on floe " << i << " (" << m << " kg)";
    }
  }
  why << ", safety factor " << settings_.stable_step.safety_factor;
  if (reason != nullptr) *reason = why.str();
  return dt;
}

}  // namespace icesim::ice
