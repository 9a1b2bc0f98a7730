#!/usr/bin/env python3
"""Generates scenarios/vessels/crab_vessel/{sections.yaml,condition.yaml} for icesim.

A parametric hull of the kind of the FhSim crab-vessel study (REFERENCES.md section 1: a Norwegian
snow-crab vessel without bulbous bow, breadth 11.2 m, draught 3.8 m, displacement 1700 t, 21
sections at 3 m spacing from 3 m aft of AP). The real offsets are not published; this form is a
plausible stand-in:

  * stations x = -3, 0, 3, ..., 57 m from the AP (21 sections, 60 m of hull in the water);
    AP at x = 0 (rudder stock), FP at the stem x = 57 m (Lpp = 57 m);
  * waterline half-breadth: parallel middle body between x_aft and x_fwd, a fine entrance
    1 - s^e forward (s from 0 at x_fwd to 1 at the stem), a slightly narrowing run to an immersed
    transom at x = -3 m;
  * sections below the waterline: Lame curves (superellipses) (y/b)^m + ((T - z)/h)^m = 1 between
    the local keel height z_keel (rising aft to the transom, and the forefoot) and the waterline,
    h = T - z_keel, sampled at 12 equal height steps (the first step is a floor with rise, the
    curve gives the bilge); m = 4 in the middle body (a full section), falling to a V forward;
  * above the waterline: straight flare to the deck at side (7.0 m above the keel).

The forward end of the parallel middle body, x_fwd, is found by bisection so that the displaced
mass at 3.8 m even-keel draught in water of 1025 kg/m^3 is 1700 t; the volume is integrated exactly
as icesim does (hydro/section_hydrostatics.cpp: polygonal sections, trapezoidal rule in x), so the
printed figures are those `icesim hydro strip` reports. Pure Python, deterministic: the committed
files are what this script writes.

Usage: python3 tools/make_crab_vessel.py [OUTPUT_DIR]   (default scenarios/vessels/crab_vessel)
"""

import math
import os
import sys

RHO = 1025.0
TARGET_MASS_KG = 1.7e6
DRAUGHT = 3.8
HALF_BREADTH = 5.6
DECK = 7.0
X_STATIONS = [-3.0 + 3.0 * i for i in range(21)]
X_STERN, X_STEM = X_STATIONS[0], X_STATIONS[-1]
LPP = 57.0
X_AFT = 15.0  # aft end of the parallel middle body
TRANSOM_BREADTH_RATIO = 0.80  # waterline half-breadth at the transom / B/2
TRANSOM_IMMERSION = 0.7  # m, keel rise aft leaves this much transom below the waterline
X_KEEL_RISE = 22.0  # the buttock starts rising aft of here
X_FOREFOOT = 48.0  # the forefoot cut-up starts forward of here
FOREFOOT_RISE = 1.6  # m at the stem
ENTRANCE_EXPONENT = 2.2
M_MID, M_STEM = 4.0, 1.6  # section (Lame) exponents
INTERVALS_BELOW, INTERVALS_ABOVE = 12, 4  # as HullMeshParams' defaults


def clamp01(v):
    return min(1.0, max(0.0, v))


def waterline_half_breadth(x, x_fwd):
    if x >= x_fwd:
        s = clamp01((x - x_fwd) / (X_STEM - x_fwd))
        return HALF_BREADTH * (1.0 - s**ENTRANCE_EXPONENT)
    if x <= X_AFT:
        s = clamp01((X_AFT - x) / (X_AFT - X_STERN))
        return HALF_BREADTH * (1.0 - (1.0 - TRANSOM_BREADTH_RATIO) * s * s)
    return HALF_BREADTH


def keel_height(x):
    if x < X_KEEL_RISE:
        s = (X_KEEL_RISE - x) / (X_KEEL_RISE - X_STERN)
        return (DRAUGHT - TRANSOM_IMMERSION) * s * s
    if x > X_FOREFOOT:
        s = (x - X_FOREFOOT) / (X_STEM - X_FOREFOOT)
        return FOREFOOT_RISE * s * s
    return 0.0


def section_exponent(x, x_fwd):
    if x <= x_fwd:
        return M_MID
    s = clamp01((x - x_fwd) / (X_STEM - x_fwd))
    return M_MID + (M_STEM - M_MID) * s


def deck_half_breadth(x, x_fwd):
    # Flare forward: the deck line is up to 30 % wider than the waterline, never wider than B/2.
    b = waterline_half_breadth(x, x_fwd)
    s = clamp01((x - x_fwd) / (X_STEM - x_fwd))
    return min(HALF_BREADTH, b * (1.0 + 0.3 * math.sin(math.pi * s) ** 0.5)) if b > 0 else 0.0


def station_offsets(x, x_fwd):
    """(z, y) from the keel to the deck, z strictly increasing."""
    b = waterline_half_breadth(x, x_fwd)
    z0 = keel_height(x)
    h = DRAUGHT - z0
    m = section_exponent(x, x_fwd)
    pts = []
    for i in range(INTERVALS_BELOW + 1):
        # Equal height steps: the hull mesh (hydro/hull_mesh_from_sections.cpp) resamples every
        # station at these same fractions of keel-to-waterline, so mesh and sections coincide.
        eta = i / INTERVALS_BELOW
        y = b * (1.0 - (1.0 - eta) ** m) ** (1.0 / m)
        z = z0 + h * eta
        pts.append((round(z, 6), round(y, 6)))
    bd = deck_half_breadth(x, x_fwd)
    for j in range(1, INTERVALS_ABOVE + 1):
        t = j / INTERVALS_ABOVE
        pts.append((round(DRAUGHT + (DECK - DRAUGHT) * t, 6), round(b + (bd - b) * t, 6)))
    # Rounding can merge the first points of a very full section: keep z strictly increasing.
    out = [pts[0]]
    for p in pts[1:]:
        if p[0] > out[-1][0]:
            out.append(p)
    return out


def hydrostatics(x_fwd):
    """Volume, LCB, KB, waterplane area, I_T, as hydro/section_hydrostatics.cpp integrates them."""
    areas, moments, wl = [], [], []
    for x in X_STATIONS:
        off = station_offsets(x, x_fwd)
        sub = [(z - DRAUGHT, y) for z, y in off if z < DRAUGHT]
        sub.append((0.0, waterline_y(off)))
        a = mz = 0.0
        for (z0, y0), (z1, y1) in zip(sub, sub[1:]):
            hh = z1 - z0
            a += hh * (y0 + y1)
            mz += 2.0 * hh * (y0 * (2 * z0 + z1) + y1 * (z0 + 2 * z1)) / 6.0
        areas.append(a)
        moments.append(mz)
        wl.append(sub[-1][1])
    w = [0.5 * ((X_STATIONS[i] - X_STATIONS[i - 1]) if i > 0 else 0.0) +
         0.5 * ((X_STATIONS[i + 1] - X_STATIONS[i]) if i + 1 < len(X_STATIONS) else 0.0)
         for i in range(len(X_STATIONS))]
    vol = sum(wi * a for wi, a in zip(w, areas))
    lcb = sum(wi * a * x for wi, a, x in zip(w, areas, X_STATIONS)) / vol
    kb = DRAUGHT + sum(wi * m for wi, m in zip(w, moments)) / vol
    awp = sum(wi * 2.0 * b for wi, b in zip(w, wl))
    it = sum(wi * 2.0 * b**3 / 3.0 for wi, b in zip(w, wl))
    return vol, lcb, kb, awp, it


def waterline_y(off):
    for (z0, y0), (z1, y1) in zip(off, off[1:]):
        if z0 <= DRAUGHT <= z1:
            return y0 + (DRAUGHT - z0) / (z1 - z0) * (y1 - y0)
    raise ValueError("offsets do not reach the waterline")


def solve_x_fwd():
    target = TARGET_MASS_KG / RHO
    lo, hi = 15.0, 50.0  # volume grows with x_fwd
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if hydrostatics(mid)[0] < target:
            lo = mid
        else:
            hi = mid
    return round(0.5 * (lo + hi), 3)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "vessels", "crab_vessel")
    os.makedirs(out_dir, exist_ok=True)
    x_fwd = solve_x_fwd()
    vol, lcb, kb, awp, it = hydrostatics(x_fwd)
    bmt = it / vol
    km = kb + bmt
    gm_target = 0.85  # m, a typical intact GM for a fishing vessel of this size
    kg = round(km - gm_target, 2)
    cb_lpp = vol / (LPP * 2 * HALF_BREADTH * DRAUGHT)
    cb_wl = vol / ((X_STEM - X_STERN) * 2 * HALF_BREADTH * DRAUGHT)

    with open(os.path.join(out_dir, "sections.yaml"), "w", encoding="ascii") as f:
        f.write("# Crab vessel body plan, written by tools/make_crab_vessel.py (do not edit by hand).\n")
        f.write("# x from the AP (forward), z above the keel, y half-breadth; metres.\n")
        f.write(f"# Forward end of the parallel middle body (solved for 1700 t): x = {x_fwd} m.\n")
        f.write(f"lpp_m: {LPP}\n")
        f.write("stations:\n")
        for x in X_STATIONS:
            off = station_offsets(x, x_fwd)
            f.write(f"  - x_m: {x}\n")
            f.write("    offsets: [" + ", ".join(f"[{z}, {y}]" for z, y in off) + "]\n")

    with open(os.path.join(out_dir, "condition.yaml"), "w", encoding="ascii") as f:
        f.write("# Crab vessel loading condition, written by tools/make_crab_vessel.py.\n")
        f.write("# Keys: hydro/loading_condition_reader.hpp; lengths in m from the AP / keel.\n")
        f.write(f"draught_m: {DRAUGHT}\n")
        f.write("trim_m: 0.0\n")
        f.write(f"mass_kg: {TARGET_MASS_KG:.1f}\n")
        f.write(f"lcg_m: {round(lcb, 2)}             # at the LCB: even keel\n")
        f.write(f"kg_m: {kg}               # KM {km:.3f} m - GM 0.85 m\n")
        f.write(f"roll_radius_of_gyration_m: {round(0.40 * 2 * HALF_BREADTH, 2)}   # 0.40 B\n")
        f.write(f"pitch_radius_of_gyration_m: {0.25 * 60.0}  # 0.25 x 60 m (length in the water)\n")
        f.write(f"yaw_radius_of_gyration_m: {0.25 * 60.0}\n")
        f.write(f"water_density_kg_m3: {RHO}\n")
        f.write("gravity_m_s2: 9.81\n")

    print(f"x_fwd {x_fwd:.3f} m  volume {vol:.3f} m3  mass {vol * RHO / 1000:.2f} t")
    print(f"LCB {lcb:.3f} m from AP  KB {kb:.3f} m  BMT {bmt:.3f} m  KM {km:.3f} m  KG {kg}")
    print(f"Awp {awp:.2f} m2  Cb(Lpp 57) {cb_lpp:.4f}  Cb(60 m in water) {cb_wl:.4f}")


if __name__ == "__main__":
    main()
