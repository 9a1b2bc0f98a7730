// The common-plane kernels (common_plane.hpp), included by common_plane.cpp once per instruction
// set inside a namespace of its own: once for the baseline target, once under
// `#pragma GCC target("avx")`, so that the same source compiles to both and the CPU picks at run
// time. Not a header: no include guard, no includes (common_plane.cpp includes everything before
// the pragma, so inline functions from headers keep the baseline target and are only inlined
// into the AVX copy, never emitted with it).

namespace {

constexpr int kMaxSectionPoints = kMaxPolygonIntersectionInput;

struct P2 {
  double u, w;
};

double cross2(const P2& o, const P2& a, const P2& b) {
  return (a.u - o.u) * (b.w - o.w) - (a.w - o.w) * (b.u - o.u);
}

// Convex hull (Andrew's monotone chain) of pts[0..n) in place; returns the hull size, CCW.
int convex_hull_2d(P2* pts, int n, P2* out) {
  // Insertion sort: the point counts are small (a few to a few tens).
  for (int i = 1; i < n; ++i) {
    const P2 p = pts[i];
    int j = i - 1;
    while (j >= 0 && (pts[j].u > p.u || (pts[j].u == p.u && pts[j].w > p.w))) {
      pts[j + 1] = pts[j];
      --j;
    }
    pts[j + 1] = p;
  }
  if (n < 3) {
    for (int i = 0; i < n; ++i) out[i] = pts[i];
    return n;
  }
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross2(out[k - 2], out[k - 1], pts[i]) <= 0.0) --k;
    out[k++] = pts[i];
  }
  for (int i = n - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross2(out[k - 2], out[k - 1], pts[i]) <= 0.0) --k;
    out[k++] = pts[i];
  }
  return k - 1;
}

// Four points in cyclic order (either orientation) written to hull as convex_hull_2d would write
// them: counter-clockwise from the least (u, w). Only if every turn is strictly convex by a margin
// far above the rounding of cross2 (about 8 eps S^2 for coordinates up to S), so that the hull's
// own orientation tests, which take the same four triangles in another order, cannot decide
// otherwise; else false and the caller takes the general hull. s bounds every coordinate's
// magnitude: any upper bound will do (a larger one only sends more slivers to the general hull), so
// the caller gives one known before the points are (not their own maximum, whose chain of
// compares waited on the last point: a sixth of the sections' profile samples).
bool convex_quad_in_hull_order(const P2& p0, const P2& p1, const P2& p2, const P2& p3, double s,
                               P2* hull) {
  const double margin = 1e-12 * s * s;
  const double c0 = cross2(p0, p1, p2), c1 = cross2(p1, p2, p3), c2 = cross2(p2, p3, p0),
               c3 = cross2(p3, p0, p1);
  std::array<P2, 4> q;
  if (c0 > margin && c1 > margin && c2 > margin && c3 > margin) {
    q = {p0, p1, p2, p3};
  } else if (c0 < -margin && c1 < -margin && c2 < -margin && c3 < -margin) {
    q = {p3, p2, p1, p0};
  } else {
    return false;
  }
  const auto less = [](const P2& a, const P2& b) { return a.u < b.u || (a.u == b.u && a.w < b.w); };
  int first = 0;
  for (int i = 1; i < 4; ++i) first = less(q[i], q[first]) ? i : first;
  for (int i = 0; i < 4; ++i) hull[i] = q[(first + i) & 3];
  return true;
}

// Support values s[i] = n . v_i of every vertex of p (one pass, reused by the section).
void support_values(const PosedPolyhedron& p, const Vec3& n, double* s) {
  for (int i = 0; i < p.num_vertices; ++i) s[i] = n.x() * p.x[i] + n.y() * p.y[i] + n.z() * p.z[i];
}

// The same values and their extreme, max over the vertices (sign +1) or min (sign -1): two
// vertices per vector register, the running extreme in registers (a scalar max after the values
// was a chain of dependent compares). The extreme is one of the values whatever the order.
using V2 = double __attribute__((vector_size(16)));  // GCC's and clang's vector extension
// The widest lanes this copy has: four doubles with AVX, else two.
#if ICESIM_KERNELS_AVX
using Lanes = double __attribute__((vector_size(32)));
#else
using Lanes = V2;
#endif
constexpr int kLaneWidth = sizeof(Lanes) / sizeof(double);
// Bit l set where lane l of a compare is true (its sign bit: movmskpd): masks of Lanes, and of the
// near-rectangle region's four lanes (V4, below) in either copy.
template <typename Mask>
unsigned lane_bits(const Mask& m) {
  constexpr int width = sizeof(Mask) / sizeof(double);
#if ICESIM_KERNELS_AVX
  if constexpr (width == 4) return static_cast<unsigned>(_mm256_movemask_pd((__m256d)m));
#endif
#if defined(__SSE2__)
  if constexpr (width == 2) return static_cast<unsigned>(_mm_movemask_pd((__m128d)m));
#endif
  unsigned bits = 0;
  for (int l = 0; l < width; ++l) bits |= unsigned{m[l] != 0} << l;
  return bits;
}
// Square roots lane by lane (correctly rounded, so the same bits as std::sqrt of each lane).
Lanes lane_sqrt(Lanes v) {
#if ICESIM_KERNELS_AVX
  return (Lanes)_mm256_sqrt_pd((__m256d)v);
#elif defined(__SSE2__)
  return (Lanes)_mm_sqrt_pd((__m128d)v);
#else
  for (int l = 0; l < kLaneWidth; ++l) v[l] = std::sqrt(v[l]);
  return v;
#endif
}
template <int Sign>
double support_values_extreme(const PosedPolyhedron& p, const Vec3& n, double* s) {
  const V2 nx{n.x(), n.x()}, ny{n.y(), n.y()}, nz{n.z(), n.z()};
  V2 e{-Sign * 1e300, -Sign * 1e300};
  const int num = p.num_vertices;
  int i = 0;
  for (; i + 1 < num; i += 2) {
    V2 x, y, z;
    std::memcpy(&x, &p.x[i], sizeof x);
    std::memcpy(&y, &p.y[i], sizeof y);
    std::memcpy(&z, &p.z[i], sizeof z);
    const V2 v = nx * x + ny * y + nz * z;
    std::memcpy(&s[i], &v, sizeof v);
    e = Sign > 0 ? (v > e ? v : e) : (v < e ? v : e);
  }
  double best = Sign > 0 ? (e[1] > e[0] ? e[1] : e[0]) : (e[1] < e[0] ? e[1] : e[0]);
  if (i < num) {
    s[i] = n.x() * p.x[i] + n.y() * p.y[i] + n.z() * p.z[i];
    best = Sign > 0 ? (s[i] > best ? s[i] : best) : (s[i] < best ? s[i] : best);
  }
  return best;
}

// Bit k set where s[k] - h > 0.0, for k < count <= 64: the vertices above a plane. Two values per
// compare and their sign bits (movmskpd), from the aligned pairs that support_values_extreme
// stored: a load that spanned two of those stores would wait for them instead of being forwarded
// (four-wide and misaligned loads measured 2 % slower). The same test as the scalar one (an
// ordered greater-than: false for NaN).
std::uint64_t above_mask(const double* s, int count, double h) {
  std::uint64_t m = 0;
  int k = 0;
#if defined(__SSE2__)
  const __m128d hh = _mm_set1_pd(h), zero = _mm_setzero_pd();
  for (; k + 1 < count; k += 2) {
    const __m128d d = _mm_sub_pd(_mm_loadu_pd(s + k), hh);
    m |= std::uint64_t(static_cast<unsigned>(_mm_movemask_pd(_mm_cmpgt_pd(d, zero)))) << k;
  }
#endif
  for (; k < count; ++k) m |= std::uint64_t{s[k] - h > 0.0} << k;
  return m;
}

// Cross-section of body p by the plane n.x = h, projected on (u, w): the crossings of its edges
// with the plane (Hopkins: clip the bodies' edges against the common plane). sv holds n . v_i.
int plane_section(const PosedPolyhedron& p, const double* sv, double h, const Vec3& u,
                  const Vec3& w, P2* hull) {
  std::array<P2, core::kMaxPolyEdges> pts;
  int m = 0;
  // The crossing of edge (e0, e1), e0 < e1 as the shape stores it (same endpoints, same rounding).
  const auto emit = [&](int e0, int e1) {
    const double s0 = sv[e0] - h, s1 = sv[e1] - h;
    const double t = s0 / (s0 - s1);
    const double x = p.x[e0] + t * (p.x[e1] - p.x[e0]);
    const double y = p.y[e0] + t * (p.y[e1] - p.y[e0]);
    const double z = p.z[e0] + t * (p.z[e1] - p.z[e0]);
    pts[m++] = P2{u.x() * x + u.y() * y + u.z() * z, w.x() * x + w.y() * y + w.z() * z};
  };
  if (const int n = p.prism_sides; n > 0) {
    // A prism's edges by index (bottom ring k, top ring n + k). Which ring vertices lie above the
    // plane, as bit masks: an edge crosses where its two ends differ, so only the few crossing
    // edges are visited (a branch per edge mispredicted often). n <= 32 (kMaxPolyVertices / 2).
    // The hull below does not depend on the order in which the crossings are found.
    const std::uint64_t ring = (std::uint64_t{1} << n) - 1;
    const std::uint64_t all = above_mask(sv, 2 * n, h);
    const std::uint64_t bottom = all & ring, top = (all >> n) & ring;
    // Bit k set where vertex k and vertex k + 1 (mod n) differ: ring edge k crosses.
    const auto ring_cuts = [&](std::uint64_t above) {
      return (above ^ ((above >> 1) | (above << (n - 1)))) & ring;
    };
    for (std::uint64_t c = ring_cuts(bottom); c != 0; c &= c - 1) {
      const int k = std::countr_zero(c);
      if (k + 1 < n)
        emit(k, k + 1);
      else
        emit(0, n - 1);
    }
    for (std::uint64_t c = ring_cuts(top); c != 0; c &= c - 1) {
      const int k = std::countr_zero(c);
      if (k + 1 < n)
        emit(n + k, n + k + 1);
      else
        emit(n, 2 * n - 1);
    }
    for (std::uint64_t c = bottom ^ top; c != 0; c &= c - 1) {
      const int k = std::countr_zero(c);
      emit(k, n + k);
    }
    // An upper bound of the section's coordinates for the quad's margin: every section point x
    // lies within the bounding sphere, so |u . x|, |w . x| <= |x| <= |centre| + radius <=
    // sqrt(3) max_i |centre_i| + radius (the margin has a factor of hundreds to spare for the
    // rounding of this bound).
    const Vec3& c = p.centre;
    const double bound =
        1.7320508075688772 * std::max(std::max(std::abs(c.x()), std::abs(c.y())), std::abs(c.z())) +
        p.radius_m;
    // The usual cut of a level floe by a steep plane: two bottom and the same two top ring
    // edges, no side edge. The bottom face joins its two crossings, the top face its two, and
    // each side face one bottom crossing to the top one above it, so the cycle is b1 b2 t2 t1
    // (pts 0 1 3 2): no sorting needed.
    if (m == 4 && bottom == top &&
        convex_quad_in_hull_order(pts[0], pts[1], pts[3], pts[2], bound, hull))
      return 4;
  } else {
    for (const auto& e : p.shape->edges()) {
      if ((sv[e[0]] - h > 0.0) != (sv[e[1]] - h > 0.0)) emit(e[0], e[1]);
    }
  }
  return convex_hull_2d(pts.data(), m, hull);
}

// Sutherland-Hodgman clip of convex polygon a (CCW) by convex polygon b (CCW); returns size. out
// needs room for 2 kMaxSectionPoints points: the passes alternate between it and a scratch
// buffer, chosen so that the last one writes into out, and the first reads a itself (no copies).
int clip_convex(const P2* a, int na, const P2* b, int nb, P2* out) {
  std::array<P2, 2 * kMaxSectionPoints> scratch;
  const P2* cur = a;
  int nc = na;
  // Wrap-around indices by comparison, not %: the integer division was a visible share of the
  // narrowphase. Each vertex's side value is computed once and carried to the next edge.
  for (int e = 0; e < nb && nc > 0; ++e) {
    P2* nxt = (nb - 1 - e) % 2 == 0 ? out : scratch.data();
    const P2& p0 = b[e];
    const P2& p1 = b[e + 1 < nb ? e + 1 : 0];
    int nn = 0;
    double sc = cross2(p0, p1, cur[0]);
    for (int i = 0; i < nc; ++i) {
      const P2& c = cur[i];
      const P2& d = cur[i + 1 < nc ? i + 1 : 0];
      const double sd = cross2(p0, p1, d);
      if (sc >= 0.0) nxt[nn++] = c;
      if ((sc >= 0.0) != (sd >= 0.0)) {
        const double t = sc / (sc - sd);
        nxt[nn++] = P2{c.u + t * (d.u - c.u), c.w + t * (d.w - c.w)};
      }
      sc = sd;
    }
    cur = nxt;
    nc = nn;
  }
  if (nb == 0)
    for (int i = 0; i < nc; ++i) out[i] = a[i];
  return nc;
}

// The intersection of two convex quads that are both near-rectangles in the plane basis: the
// usual contact region of two level floes pressed side to side (96 % of the contacts of the
// settled benchmark pack). Their sections by a vertical plane are bottom, side, top and side,
// with u vertical and w horizontal (plane_basis), so each quad's edges, counter-clockwise, run
// within 26.6 degrees (minor component < half the major) of +u, +w, -u and -w: edge 0 low (it
// bounds the low w side), 1 right, 2 high, 3 left. The region is the intersection of eight
// half-planes, a pair per direction. Over the box B = bbox(a) n bbox(b), which contains the
// region, the tighter half-plane of a pair is the same everywhere unless the pair's lines cross
// within B's extent along them. Then the region is B n Z, with Z the quad of the four tighter
// lines, and if Z lies in B it is Z itself. The Sutherland-Hodgman clip finds the same region in
// four passes that each wait for the last one's divisions; here the four edges, and then the four
// corners, are four vector lanes. Returns false, for the clip, when a pair's lines cross within
// the extent (a pentagon or more), when Z is empty, inverted or a sliver, or when it leaves B;
// else gives Z's corners counter-clockwise (from the left and low lines' one) in lanes zu, zw.
// They are line crossings, so they equal the clip's up to round-off (not bit for bit).
using V4 = double __attribute__((vector_size(32)));
// Lane rotations as macros, and V4 passed by reference: a function taking or returning V4 by value
// would have an ABI that depends on the target.
#define ICESIM_NEXT_LANE(v) (V4{(v)[1], (v)[2], (v)[3], (v)[0]})  // lane k gets lane k + 1
#define ICESIM_PREV_LANE(v) (V4{(v)[3], (v)[0], (v)[1], (v)[2]})  // lane k gets lane k - 1
double lane_min(const V4& v) { return std::min(std::min(v[0], v[1]), std::min(v[2], v[3])); }
double lane_max(const V4& v) { return std::max(std::max(v[0], v[1]), std::max(v[2], v[3])); }

// A quad in hull order (convex_hull_2d and convex_quad_in_hull_order: counter-clockwise from the
// least (u, w)) starts at its low-left corner (the low edge first) or at its left-high one (the
// left edge first). Its corners from the low edge's start, as u and w lanes; false if it is not a
// near-rectangle. Which start it is is data, about half each way: a select, not a branch.
bool near_rectangle(const P2* p, V4& u, V4& w) {
  const V4 pu{p[0].u, p[1].u, p[2].u, p[3].u}, pw{p[0].w, p[1].w, p[2].w, p[3].w};
  const V4 nu = ICESIM_NEXT_LANE(pu), nw = ICESIM_NEXT_LANE(pw);
  const V4 du = nu - pu, dw = nw - pw;
  const V4 half_u = (du < 0.0 ? -du : du) * 0.5, half_w = (dw < 0.0 ? -dw : dw) * 0.5;
  const unsigned plus_u = lane_bits(du > half_w), minus_u = lane_bits(-du > half_w);
  const unsigned plus_w = lane_bits(dw > half_u), minus_w = lane_bits(-dw > half_u);
  const bool from_low = ((plus_u & 1) | (plus_w & 2) | (minus_u & 4) | (minus_w & 8)) == 15;
  const bool from_left = ((plus_u & 2) | (plus_w & 4) | (minus_u & 8) | (minus_w & 1)) == 15;
  if (!(from_low | from_left)) return false;
  u = from_low ? pu : nu;
  w = from_low ? pw : nw;
  return true;
}

bool near_rectangles_intersection(const P2* pa, const P2* pb, V4& zu, V4& zw) {
  V4 au, aw, bu, bw;
  if (!near_rectangle(pa, au, aw) || !near_rectangle(pb, bu, bw)) return false;
  double ulo = std::max(lane_min(au), lane_min(bu)), uhi = std::min(lane_max(au), lane_max(bu));
  double wlo = std::max(lane_min(aw), lane_min(bw)), whi = std::min(lane_max(aw), lane_max(bw));
  if (!((ulo < uhi) & (wlo < whi))) return false;  // empty or degenerate: the clip decides
  // B enlarged a little, so that the corners' round-off does not take them out of it (any
  // enlargement keeps the argument exact: the tighter lines are decided over the enlarged box).
  const double s =
      std::max(std::max(std::abs(ulo), std::abs(uhi)), std::max(std::abs(wlo), std::abs(whi)));
  const double pad = 1e-9 * s;
  ulo -= pad;
  uhi += pad;
  wlo -= pad;
  whi += pad;
  // Lane k: edge k of each quad, a0 -> a1 and b0 -> b1, directions d and e. b's side value
  // (cross2(b0, b1, x)) at the point of a's line with coordinate c along the edge (u for edges 0
  // and 2, w for 1 and 3) is s0 + (c - c0) k / dc, linear in c. Its sign at the two ends of B's
  // extent, with the division by dc replaced by a multiplication by dc and by dc's sign, which
  // the direction gives (+ for edges 0 and 1, - for 2 and 3).
  const V4 du = ICESIM_NEXT_LANE(au) - au, dw = ICESIM_NEXT_LANE(aw) - aw;
  const V4 eu = ICESIM_NEXT_LANE(bu) - bu, ew = ICESIM_NEXT_LANE(bw) - bw;
  const V4 s0 = eu * (aw - bw) - ew * (au - bu);
  const V4 k = eu * dw - ew * du;
  const V4 c0{au[0], aw[1], au[2], aw[3]}, dc{du[0], dw[1], du[2], dw[3]};
  const V4 lo{ulo, wlo, ulo, wlo}, hi{uhi, whi, uhi, whi}, sign{1.0, 1.0, -1.0, -1.0};
  const V4 f_lo = sign * (dc * s0 + (lo - c0) * k), f_hi = sign * (dc * s0 + (hi - c0) * k);
  // a's line inside b's half-plane over the extent: a's half-plane is the tighter; outside: b's.
  const auto a_tighter = (f_lo >= 0.0) & (f_hi >= 0.0);
  const auto b_tighter = (f_lo <= 0.0) & (f_hi <= 0.0);
  if (lane_bits(a_tighter | b_tighter) != 15) return false;  // a pair's lines cross within the box
  const V4 lu = a_tighter ? au : bu, lw = a_tighter ? aw : bw;  // the tighter lines: a point
  const V4 tu = a_tighter ? du : eu, tw = a_tighter ? dw : ew;  // and the direction
  // Corner k: line k - 1 (through p, direction q) crossing line k.
  const V4 pu = ICESIM_PREV_LANE(lu), pw = ICESIM_PREV_LANE(lw);
  const V4 qu = ICESIM_PREV_LANE(tu), qw = ICESIM_PREV_LANE(tw);
  const V4 t = ((lu - pu) * tw - (lw - pw) * tu) / (qu * tw - qw * tu);
  zu = pu + t * qu;
  zw = pw + t * qw;
  // Z is the quad of these corners if it turns left at each by more than the hull's margin
  // (slivers go to the clip) and runs along each line's own direction (a quad of lines whose
  // half-planes do not meet also turns left, along the reversed directions). Z in B (its corners
  // in the box): the region is Z.
  const V4 z1u = ICESIM_NEXT_LANE(zu), z1w = ICESIM_NEXT_LANE(zw);
  const V4 z2u = ICESIM_NEXT_LANE(z1u), z2w = ICESIM_NEXT_LANE(z1w);
  const V4 turn = (z1u - zu) * (z2w - zw) - (z1w - zw) * (z2u - zu);
  const V4 along = (z1u - zu) * tu + (z1w - zw) * tw;
  const auto in_box = (zu >= ulo) & (zu <= uhi) & (zw >= wlo) & (zw <= whi);
  return lane_bits(in_box & (turn > 1e-12 * s * s) & (along > 0.0)) == 15;
}
#undef ICESIM_NEXT_LANE
#undef ICESIM_PREV_LANE

// The intersection of the two sections (convex, counter-clockwise) into out: by the
// near-rectangle path where it applies and is allowed (*used, if given, says whether), else by
// the clip; returns its size. Inlined: with two callers (the contact region and the tests' entry)
// clang kept it out of line, which cost 2 % of the contact benchmark's step.
__attribute__((always_inline)) inline int section_intersection(const P2* pa, int na, const P2* pb,
                                                               int nb, bool near_rectangle_path,
                                                               P2* out, bool* used) {
  V4 zu, zw;
  const bool lanes =
      near_rectangle_path && na == 4 && nb == 4 && near_rectangles_intersection(pa, pb, zu, zw);
  if (used != nullptr) *used = lanes;
  if (lanes) {
    for (int k = 0; k < 4; ++k) out[k] = P2{zu[k], zw[k]};
    return 4;
  }
  return (na >= 3 && nb >= 3) ? clip_convex(pa, na, pb, nb, out) : 0;
}

// Area and centroid of a polygon (shoelace formula).
double polygon_area_centroid(const P2* p, int n, P2& centroid) {
  double a2 = 0.0, cu = 0.0, cw = 0.0;
  for (int i = 0; i < n; ++i) {
    const P2& p0 = p[i];
    const P2& p1 = p[i + 1 < n ? i + 1 : 0];
    const double c = p0.u * p1.w - p1.u * p0.w;
    a2 += c;
    cu += (p0.u + p1.u) * c;
    cw += (p0.w + p1.w) * c;
  }
  if (std::abs(a2) > 0.0) centroid = P2{cu / (3.0 * a2), cw / (3.0 * a2)};
  return 0.5 * a2;
}

void plane_basis(const Vec3& n, Vec3& u, Vec3& w) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = n.cross(t).normalized();
  w = n.cross(u);
}

// The local extent of a body along n near the common plane, for the depth weighting: the plane
// of its face most nearly parallel to the common plane (its contact face), if that face is
// within about 30 degrees of the plane, else flat (the body meets the plane with a corner or an
// edge, whose section is symmetric about the contact). Between cos = 0.8 and 0.9 the two blend
// linearly, so the point moves continuously when a face turns past the threshold.
struct ContactFace {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0, inv_cos = 0.0, weight = 0.0;
  // sign +1: the face of body A facing along n (max n_f . n); -1: B's face facing against n.
  void pick(const PosedPolyhedron& p, const Vec3& n, double sign) {
    double best = -2.0;
    int f_best = -1;
    for (int f = 0; f < p.num_faces; ++f) {  // selects: which face wins is data
      const double c = sign * p.face_normal[f].dot(n);
      const bool better = c > best;
      f_best = better ? f : f_best;
      best = better ? c : best;
    }
    weight = std::clamp((best - 0.8) / 0.1, 0.0, 1.0);
    if (weight > 0.0) {
      normal = p.face_normal[f_best];
      offset = p.face_offset[f_best];
      inv_cos = 1.0 / normal.dot(n);
    }
  }
  // Signed distance along n from the point x on the plane to this face (planar), blended with
  // the flat value `flat` (the support plane's distance from the common plane).
  double extent(const Vec3& x, double flat) const {
    if (weight == 0.0) return flat;
    const double planar = (offset - normal.dot(x)) * inv_cos;
    return flat + weight * (planar - flat);
  }
};

// Contact area and point from the two sections (polygons in the plane basis u, w). The point is
// the centre of the overlap volume projected on the plane: the centroid of the intersection
// weighted by the local overlap depth delta(x) = top_A(x) - bottom_B(x) along n, with top_A and
// bottom_B the contact faces' planes (ContactFace), integrated exactly over the polygon (delta is
// linear). This is the
// centre of pressure of a normal pressure proportional to the local overlap (a Winkler layer,
// the elastic-foundation contact model, Johnson 1985 "Contact Mechanics" sec. 5.9), the point at
// which the volume-based contact force acts (Feng, Han & Owen 2012, "Energy-conserving contact
// interaction models for arbitrarily shaped discrete elements", CMAME 205-208:169). Unlike the
// plain area centroid it moves towards the deeper side when a resting face tilts, giving the
// restoring moment (k / A_c) J theta of a face contact. a == nullptr: body A is a hull triangle,
// whose extent along n is its own plane at offset top_a_plane.
void contact_region(const P2* pa, int na, const P2* pb, int nb, const Vec3& n, const Vec3& u,
                    const Vec3& w, const Vec3& fallback, const PosedPolyhedron* a,
                    double top_a_plane, const PosedPolyhedron& b, bool near_rectangle_region,
                    CommonPlaneResult& r) {
  std::array<P2, 2 * kMaxSectionPoints> inter;
  const int ni = section_intersection(pa, na, pb, nb, near_rectangle_region, inter.data(), nullptr);
  P2 c{0.0, 0.0};
  double area = ni >= 3 ? polygon_area_centroid(inter.data(), ni, c) : 0.0;
  if (!(area > 0.0)) {
    // Degenerate region (edge-edge or vertex contact): the mean of both sections' points.
    area = 0.0;
    c = P2{0.0, 0.0};
    const int m = na + nb;
    if (m == 0) c = P2{u.dot(fallback), w.dot(fallback)};  // round-off only: no crossing found
    for (int i = 0; i < na; ++i) c = P2{c.u + pa[i].u / m, c.w + pa[i].w / m};
    for (int i = 0; i < nb; ++i) c = P2{c.u + pb[i].u / m, c.w + pb[i].w / m};
  } else {
    // Local overlap depth delta = top_A - bottom_B at each vertex of the intersection, from the
    // two contact faces' planes. The plane bisects the overlap, so the support planes lie at
    // +/- d/2 from it.
    ContactFace fa, fb;
    if (a != nullptr) fa.pick(*a, n, 1.0);
    fb.pick(b, n, -1.0);
    const double half = 0.5 * r.depth_m;
    const double top_flat = a != nullptr ? half : top_a_plane - r.plane_offset_m;
    const Vec3 o = r.plane_offset_m * n;
    std::array<double, 2 * kMaxSectionPoints> depth;
    for (int i = 0; i < ni; ++i) {
      const Vec3 p = o + inter[i].u * u + inter[i].w * w;
      depth[i] = std::max(0.0, fa.extent(p, top_flat) - fb.extent(p, -half));
    }
    // Fan triangles from vertex 0 with depth linear on each: int delta dA = T (d0 + d1 + d2) / 3
    // and int delta x dA = T/12 [(d0 + d1 + d2)(x0 + x1 + x2) + d0 x0 + d1 x1 + d2 x2] (the
    // linear-triangle mass matrix, int phi_i phi_j dA = T (1 + delta_ij) / 12). Exact for a face
    // contact, where delta is linear over the whole region.
    double vol = 0.0, mu = 0.0, mw = 0.0;
    for (int i = 1; i + 1 < ni; ++i) {
      const P2& p0 = inter[0];
      const P2& p1 = inter[i];
      const P2& p2 = inter[i + 1];
      const double t = 0.5 * cross2(p0, p1, p2);
      const double d0 = depth[0], d1 = depth[i], d2 = depth[i + 1];
      const double ds = d0 + d1 + d2;
      vol += t * ds / 3.0;
      mu += t / 12.0 * (ds * (p0.u + p1.u + p2.u) + d0 * p0.u + d1 * p1.u + d2 * p2.u);
      mw += t / 12.0 * (ds * (p0.w + p1.w + p2.w) + d0 * p0.w + d1 * p1.w + d2 * p2.w);
    }
    if (vol > 1e-12 * area * r.depth_m) c = P2{mu / vol, mw / vol};
  }
  r.area_m2 = area;
  r.point = r.plane_offset_m * n + c.u * u + c.w * w;
}

struct Search {
  const PosedPolyhedron& a;
  const PosedPolyhedron& b;
  double best_gap = -1e300;
  Vec3 best_n = Vec3::UnitX();
  // Each returns true if its candidate separates the bodies (the search can stop).
  // A face normal of A: max over A is the face's own offset, one support loop is enough.
  bool consider_face_a(int f) {
    const Vec3& n = a.face_normal[f];
    return take(n, b.min_dot(n) - a.face_offset[f]);
  }
  // A reversed face normal of B: min over B of -n_B . x is -offset.
  bool consider_face_b(int f) {
    const Vec3 n = -b.face_normal[f];
    return take(n, -b.face_offset[f] - a.max_dot(n));
  }
  bool take(const Vec3& n, double g) {
    if (g > best_gap) {
      best_gap = g;
      best_n = n;
    }
    return g > 0.0;
  }
};

// A separated pair: the separating axis found (normal) and the gap along it (-depth), so callers
// can cache the axis and test it first next time.
CommonPlaneResult& separated(const Search& s, CommonPlaneResult& r) {
  r.normal = s.best_n;
  r.depth_m = -s.best_gap;
  return r;
}

// The warm search's candidates, gathered first and evaluated together: the support values of a
// batch are computed four candidates at a time over each body's vertices (two-lane vector
// registers, instead of one latency-bound loop per candidate), then taken in the order the
// sequential search takes them, with the same arithmetic per value, so the result is bit for bit
// that of evaluating them one at a time.
struct CandidateBatch {
  static constexpr int kCapacity = 32;
  enum Kind : std::uint8_t { kGeneral, kFaceA, kFaceB };
  int count = 0;
  // Room for a last chunk's padding lanes past the capacity (chunks of up to 8).
  alignas(32) std::array<double, kCapacity + 7> nx, ny, nz, max_a, min_b;
  std::array<double, kCapacity> offset;
  std::array<Kind, kCapacity> kind;
  bool full() const { return count == kCapacity; }
  void add(const Vec3& n, Kind k, double face_offset) {
    nx[count] = n.x();
    ny[count] = n.y();
    nz[count] = n.z();
    offset[count] = face_offset;
    kind[count] = k;
    ++count;
  }
  // max over A's (ring) vertices of n . a, min over B's, each plus the extrusion's share: the
  // arithmetic of PosedPolyhedron::max_dot / min_dot, per candidate. A chunk of candidates keeps
  // its running maxima and minima in vector registers over all the vertices (two registers of
  // two lanes, or with AVX of four); an inner loop over the whole batch instead stored and
  // reloaded every accumulator at every vertex (5 % of the bench's step). The lanes past the count
  // hold a zero normal; their results are never read.
  static constexpr int kWidth = kLaneWidth;
  static constexpr int kChunk = 2 * kWidth;  // candidates per chunk: two registers
  void support(const PosedPolyhedron& a, const PosedPolyhedron& b) {
    const int k = count;
    const int padded = (k + kChunk - 1) / kChunk * kChunk;
    for (int c = k; c < k + kChunk - 1; ++c) nx[c] = ny[c] = nz[c] = 0.0;  // fixed count: no memset
    // Plain copies to and from the arrays (no function returning a vector: its ABI would
    // depend on the target).
    for (int c0 = 0; c0 < padded; c0 += kChunk) {
      Lanes x0, x1, y0, y1, z0, z1;
      std::memcpy(&x0, &nx[c0], sizeof x0);
      std::memcpy(&x1, &nx[c0 + kWidth], sizeof x1);
      std::memcpy(&y0, &ny[c0], sizeof y0);
      std::memcpy(&y1, &ny[c0 + kWidth], sizeof y1);
      std::memcpy(&z0, &nz[c0], sizeof z0);
      std::memcpy(&z1, &nz[c0 + kWidth], sizeof z1);
      Lanes hi0 = Lanes{} - 1e300, hi1 = hi0, lo0 = Lanes{} + 1e300, lo1 = lo0;
      for (int i = 0; i < a.ring_vertices; ++i) {
        const double x = a.x[i], y = a.y[i], z = a.z[i];
        const Lanes v0 = x0 * x + y0 * y + z0 * z, v1 = x1 * x + y1 * y + z1 * z;
        hi0 = v0 > hi0 ? v0 : hi0;
        hi1 = v1 > hi1 ? v1 : hi1;
      }
      for (int i = 0; i < b.ring_vertices; ++i) {
        const double x = b.x[i], y = b.y[i], z = b.z[i];
        const Lanes v0 = x0 * x + y0 * y + z0 * z, v1 = x1 * x + y1 * y + z1 * z;
        lo0 = v0 < lo0 ? v0 : lo0;
        lo1 = v1 < lo1 ? v1 : lo1;
      }
      std::memcpy(&max_a[c0], &hi0, sizeof hi0);
      std::memcpy(&max_a[c0 + kWidth], &hi1, sizeof hi1);
      std::memcpy(&min_b[c0], &lo0, sizeof lo0);
      std::memcpy(&min_b[c0 + kWidth], &lo1, sizeof lo1);
    }
    const Vec3 ea = a.extrude, eb = b.extrude;
    for (int c = 0; c < k; ++c) {
      const double e_a = nx[c] * ea.x() + ny[c] * ea.y() + nz[c] * ea.z();
      const double e_b = nx[c] * eb.x() + ny[c] * eb.y() + nz[c] * eb.z();
      max_a[c] += e_a > 0.0 ? e_a : 0.0;
      min_b[c] += e_b < 0.0 ? e_b : 0.0;
    }
  }
  // Takes the batch in order into the search; true if a candidate separates the bodies.
  bool flush(Search& s) {
    if (count == 0) return false;
    support(s.a, s.b);
    const int k = count;
    count = 0;
    // Search::take for each candidate in order, the best kept by selects (which candidate wins
    // is data, and a branch on it was mispredicted): the same strict > as take, so the same one.
    int best = -1;
    double best_gap = s.best_gap;
    bool separates = false;
    for (int c = 0; c < k; ++c) {
      // A face of A: min_b - offset; a face of B: -offset - max_a; else min_b - max_a (selects:
      // the kinds' pattern varies from pair to pair).
      const double lhs = kind[c] == kFaceB ? -offset[c] : min_b[c];
      const double rhs = kind[c] == kFaceA ? offset[c] : max_a[c];
      const double g = lhs - rhs;
      const bool better = g > best_gap;
      best = better ? c : best;
      best_gap = better ? g : best_gap;
      if (g > 0.0) {  // separates: the search stops here (rare in contact: predictable)
        separates = true;
        break;
      }
    }
    if (best >= 0) {
      s.best_gap = best_gap;
      s.best_n = Vec3(nx[best], ny[best], nz[best]);
    }
    return separates;
  }
};

// Bit f set where sign * face_normal[f] . n0 >= cone: the faces whose normal lies in the warm
// cone (num_faces <= kMaxPolyFaces = 64).
std::uint64_t cone_mask(const PosedPolyhedron& p, const Vec3& n0, double sign, double cone) {
  std::uint64_t m = 0;
  for (int f = 0; f < p.num_faces; ++f)
    m |= std::uint64_t{sign * p.face_normal[f].dot(n0) >= cone} << f;
  return m;
}

// Whether edge direction e can enter an edge-pair normal in the cone: |e . n0| <= band.
bool in_band(const Vec3& e, const Vec3& n0, double band) { return std::abs(e.dot(n0)) <= band; }

// The band edges' indices in index order into out; returns their count. Branch-free: every index
// is written, the count decides.
int band_edges(const PosedPolyhedron& p, const Vec3& n0, double band, int* out) {
  int k = 0;
  for (int i = 0; i < p.num_edge_dirs; ++i) {
    out[k] = i;
    k += in_band(p.edge_dir[i], n0, band) ? 1 : 0;
  }
  return k;
}

// The same for B, written as structure of arrays (x, y, z) for the edge-pair lanes, padded with
// zeros to the next lane (the arrays have room for a whole register past the last edge); computed
// before the face candidates, so that these scalar stores have reached the cache when the lanes
// load them (a vector load from several pending stores is not forwarded and waits).
int band_edges_soa(const PosedPolyhedron& p, const Vec3& n0, double band, double* ex, double* ey,
                   double* ez) {
  int k = 0;
  for (int i = 0; i < p.num_edge_dirs; ++i) {
    const Vec3& e = p.edge_dir[i];
    ex[k] = e.x();
    ey[k] = e.y();
    ez[k] = e.z();
    k += in_band(e, n0, band) ? 1 : 0;
  }
  // The padding as one vector store per array: GCC turned a loop of scalar stores into three
  // memset calls (1 % of the bench's instructions).
  const Lanes zero{};
  std::memcpy(&ex[k], &zero, sizeof zero);
  std::memcpy(&ey[k], &zero, sizeof zero);
  std::memcpy(&ez[k], &zero, sizeof zero);
  return k;
}

}  // namespace

CommonPlaneResult common_plane(const PosedPolyhedron& a, const PosedPolyhedron& b,
                               const Vec3* warm_normal, const CommonPlaneOptions& options) {
  // By the separating-axis theorem for convex polyhedra, the maximum of g over all directions is
  // attained, when the bodies overlap, at a face normal of the Minkowski difference A - B: a face
  // normal of A, a reversed face normal of B, or a cross product of an edge direction of A with
  // one of B (Gottschalk et al. 1996, OBBTree, SIGGRAPH, sec. 4; the candidate planes FCP moves
  // between). The best candidate is the exact common plane; a separating one ends the search.
  // Warm start (Nezami et al. 2004: iterate from the previous common plane) keeps only candidates
  // within a cone around the previous normal: the contact stays on its continuous branch, and a
  // persisting contact costs a handful of candidates instead of all of them.
  CommonPlaneResult r;
  Search s{a, b};
  const Vec3 ab = b.centre - a.centre;
  const bool warm = warm_normal != nullptr;
  const Vec3 n0 = warm ? warm_normal->normalized() : Vec3::Zero();
  const double cone = options.warm_cone_cos;
  // An edge direction e can enter a candidate e x e' within the cone only if |e . n0| <= sin.
  const double edge_band = std::sqrt(std::max(0.0, 1.0 - cone * cone));
  if (warm) {
    std::array<int, core::kMaxPolyEdgeDirections> ea;
    const int na = band_edges(a, n0, edge_band, ea.data());
    // B's band edges as structure of arrays, so that the cone test below runs a lane per edge
    // pair (the padding lanes are dropped by the count).
    alignas(32) std::array<double, core::kMaxPolyEdgeDirections + kLaneWidth> bx, by, bz;
    const int nb = band_edges_soa(b, n0, edge_band, bx.data(), by.data(), bz.data());
    // A warm search evaluates every candidate of the cone unless one separates: batched.
    CandidateBatch batch;
    const auto add = [&](const Vec3& n, CandidateBatch::Kind k, double offset) {
      batch.add(n, k, offset);
      return batch.full() && batch.flush(s);
    };
    if (add(n0, CandidateBatch::kGeneral, 0.0)) return separated(s, r);
    // Each filter first computes its test for every face or edge (a loop without branches, as
    // bit masks), then visits only the few that pass, in index order: a branch per face and
    // edge was a large share of the mispredicted branches.
    for (std::uint64_t m = cone_mask(a, n0, 1.0, cone); m != 0; m &= m - 1) {
      const int f = std::countr_zero(m);
      if (add(a.face_normal[f], CandidateBatch::kFaceA, a.face_offset[f])) return separated(s, r);
    }
    for (std::uint64_t m = cone_mask(b, n0, -1.0, cone); m != 0; m &= m - 1) {
      const int f = std::countr_zero(m);
      if (add(-b.face_normal[f], CandidateBatch::kFaceB, b.face_offset[f])) return separated(s, r);
    }
    const double cone2 = cone * cone;
    // Per pair (A's band edge i, B's band edge j): the cross product, its squared length and its
    // component along n0, computed in lanes over j without a branch, then taken for the pairs
    // kept, in j order. The expressions are those of Eigen's cross(), squaredNorm() and dot(), in
    // the same order, so the candidates are bit for bit those of testing each pair on its own.
    const Lanes n0x = Lanes{} + n0.x(), n0y = Lanes{} + n0.y(), n0z = Lanes{} + n0.z();
    const Lanes cone2v = Lanes{} + cone2, tiny = Lanes{} + 1e-12;
    for (int i = 0; i < na; ++i) {
      const Vec3& e = a.edge_dir[ea[i]];
      const Lanes ex = Lanes{} + e.x(), ey = Lanes{} + e.y(), ez = Lanes{} + e.z();
      for (int j0 = 0; j0 < nb; j0 += kLaneWidth) {
        Lanes x, y, z;
        std::memcpy(&x, &bx[j0], sizeof x);
        std::memcpy(&y, &by[j0], sizeof y);
        std::memcpy(&z, &bz[j0], sizeof z);
        const Lanes qx = ey * z - ez * y, qy = ez * x - ex * z, qz = ex * y - ey * x;
        const Lanes q2 = qx * qx + qy * qy + qz * qz;
        const Lanes qa = qx * n0x + qy * n0y + qz * n0z;
        // Parallel edges (covered by the face normals) and normals outside the cone drop out:
        // kept where neither test holds (as !(a < b), true for NaN like the scalar test). The
        // padding lanes past nb are dropped by the count.
        const unsigned drop = lane_bits((q2 < tiny) | (qa * qa < cone2v * q2));
        unsigned keep = ~drop & ((1u << std::min(kLaneWidth, nb - j0)) - 1);
        if (keep == 0) continue;
        // 1 / |q| for all lanes at once: a lane's square root and division are correctly rounded,
        // so the same bits as the scalar ones, and the kept pairs no longer queue for the divider
        // one by one. The dropped lanes' values (possibly of a zero length) are never read.
        const Lanes inv_len = (Lanes{} + 1.0) / lane_sqrt(q2);
        alignas(32) std::array<double, kLaneWidth> cx, cy, cz, inv, along;
        std::memcpy(cx.data(), &qx, sizeof qx);
        std::memcpy(cy.data(), &qy, sizeof qy);
        std::memcpy(cz.data(), &qz, sizeof qz);
        std::memcpy(inv.data(), &inv_len, sizeof inv_len);
        std::memcpy(along.data(), &qa, sizeof qa);
        for (; keep != 0; keep &= keep - 1) {
          const int l = std::countr_zero(keep);
          // Oriented along n0: the scale's sign bit flipped where along < 0 (false for -0 and
          // NaN, as the scalar test), not a branch or a select, which GCC compiles as a branch:
          // the sign is data, about half each way. One division instead of three; (-c) inv and
          // c (-inv) are the same bits.
          const double scale = std::bit_cast<double>(std::bit_cast<std::uint64_t>(inv[l]) ^
                                                     (std::uint64_t{along[l] < 0.0} << 63));
          const Vec3 n = Vec3(cx[l], cy[l], cz[l]) * scale;
          if (add(n, CandidateBatch::kGeneral, 0.0)) return separated(s, r);
        }
      }
    }
    if (batch.flush(s)) return separated(s, r);
  } else {
    // A cold search on a pair that does not touch usually ends at a face normal: those one at a
    // time. The edge pairs (most of the candidates: 60 of a pair of octagonal prisms' 80) are
    // batched as the warm ones are; a pair that reaches them mostly touches (a new contact),
    // and then every candidate is evaluated anyway.
    for (int f = 0; f < a.num_faces; ++f) {
      if (s.consider_face_a(f)) return separated(s, r);
    }
    for (int f = 0; f < b.num_faces; ++f) {
      if (s.consider_face_b(f)) return separated(s, r);
    }
    CandidateBatch batch;
    for (int i = 0; i < a.num_edge_dirs; ++i) {
      for (int j = 0; j < b.num_edge_dirs; ++j) {
        Vec3 n = a.edge_dir[i].cross(b.edge_dir[j]);
        const double len2 = n.squaredNorm();
        if (len2 < 1e-12) continue;  // parallel edges: covered by the face normals
        // Oriented from A to B by the centre-to-centre vector (Gottschalk et al. 1996).
        if (n.dot(ab) < 0.0) n = -n;
        n *= 1.0 / std::sqrt(len2);
        batch.add(n, CandidateBatch::kGeneral, 0.0);
        if (batch.full() && batch.flush(s)) return separated(s, r);
      }
    }
    if (batch.flush(s)) return separated(s, r);
  }
  const Vec3 n = s.best_n;
  std::array<double, core::kMaxPolyVertices> sa, sb;
  const double ha = support_values_extreme<1>(a, n, sa.data());
  const double hb = support_values_extreme<-1>(b, n, sb.data());
  r.normal = n;
  r.depth_m = ha - hb;
  r.plane_offset_m = 0.5 * (ha + hb);  // the plane bisects the overlap (Hopkins' common plane)
  if (!(r.depth_m > 0.0)) return r;
  r.in_contact = true;
  Vec3 u, w;
  plane_basis(n, u, w);
  std::array<P2, core::kMaxPolyEdges + 1> pa, pb;
  // Both bodies' cross-sections by the common plane; A_c is the area of their intersection. The
  // plane lies d/2 inside each body, so each section is that body's contact face (face contact)
  // or the cut through its penetrating corner or edge.
  const int npa = plane_section(a, sa.data(), r.plane_offset_m, u, w, pa.data());
  const int npb = plane_section(b, sb.data(), r.plane_offset_m, u, w, pb.data());
  contact_region(pa.data(), npa, pb.data(), npb, n, u, w, 0.5 * (a.centre + b.centre), &a, 0.0, b,
                 options.near_rectangle_region, r);
  return r;
}

CommonPlaneResult common_plane_triangle(const Vec3& t0, const Vec3& t1, const Vec3& t2, int panel,
                                        const PosedPolyhedron& b) {
  CommonPlaneResult r;
  r.panel = panel;
  Vec3 n = (t1 - t0).cross(t2 - t0);
  const double len = n.norm();
  if (!(len > 0.0)) return r;  // degenerate panel
  n /= len;
  const double ha = n.dot(t0);
  const double hb = b.min_dot(n);
  r.normal = n;
  r.depth_m = ha - hb;
  r.plane_offset_m = 0.5 * (ha + hb);
  // No contact unless B is on the water side and straddles the panel's plane: a body wholly
  // behind the plane belongs to panels on another side of the hull.
  if (!(r.depth_m > 0.0) || !(b.max_dot(n) > ha)) return r;
  Vec3 u, w;
  plane_basis(n, u, w);
  std::array<P2, 3> tri{P2{u.dot(t0), w.dot(t0)}, P2{u.dot(t1), w.dot(t1)},
                        P2{u.dot(t2), w.dot(t2)}};
  // (u, w, n) is right-handed and the triangle is CCW about n, so tri is CCW in (u, w).
  std::array<P2, core::kMaxPolyEdges + 1> pb;
  std::array<double, core::kMaxPolyVertices> sb;
  support_values(b, n, sb.data());
  // B's cross-section by the common plane, clipped to the triangle (never a near-rectangle pair:
  // the triangle is no quad).
  const int nb = plane_section(b, sb.data(), r.plane_offset_m, u, w, pb.data());
  contact_region(tri.data(), 3, pb.data(), nb, n, u, w, b.centre, nullptr, ha, b, false, r);
  r.in_contact = r.area_m2 > 0.0;
  return r;
}

// For tests (common_plane.hpp): at most kMaxSectionPoints points in a and in b (the caller
// checks); out has room for twice that.
int convex_polygon_intersection(const core::Vec2* a, int na, const core::Vec2* b, int nb,
                                core::Vec2* out, bool near_rectangle_path, bool& used_it) {
  std::array<P2, kMaxSectionPoints> pa, pb;
  std::array<P2, 2 * kMaxSectionPoints> pi;
  for (int k = 0; k < na; ++k) pa[k] = P2{a[k].x(), a[k].y()};
  for (int k = 0; k < nb; ++k) pb[k] = P2{b[k].x(), b[k].y()};
  const int n =
      section_intersection(pa.data(), na, pb.data(), nb, near_rectangle_path, pi.data(), &used_it);
  for (int k = 0; k < n; ++k) out[k] = core::Vec2(pi[k].u, pi[k].w);
  return n;
}
