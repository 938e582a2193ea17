#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The frictional energy per cycle of shear.in from an energy balance measured inside LAMMPS.

Reads the directory that `shear.in -var energy yes -var energy_dir DIR` wrote (shear_energy.in)
and prints, per cycle, D = W + J − ΔK − ΔK_rot − ΔE_n − ΔE_t: the work W of the sheared periodic
images on the cell, the kinetic energy J that `remap v` gives atoms crossing the y boundary, the
change of the kinetic energy (translational, rotational) and of the elastic energy stored in the
contacts (normal E_n, tangential E_t); for elfric also its own friction work over the cycle.
docs/lammps.md, "A packing under cyclic shear: friction energy per cycle", derives every term.

Usage: shear_energy.py DIR MODEL [--E 1e7] [--nu 0.3] [--dt 2e-6] [--steps-per-cycle 2000]
       [--table] [--check TOL] [--drop TERM]
--check TOL (elfric): exit 1 unless every cycle's |D − own work| <= TOL × own work.
--drop TERM: leave one term out (W, J, K, Krot, En, Et, virial, torque, C): a negative control.
"""
import argparse
import glob
import math
import os
import sys

# steps.txt columns after the step (shear_energy.in's fix ave/time)
KE, KROT, S_YFX, W_XY, TORQUE, JUMP, RATE, OWN, TILT = range(9)


def read_steps(path):
    rows = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                v = line.split()
                rows[int(v[0])] = [float(x) for x in v[1:]]
    return rows


def read_snapshot(path):
    """A dump file: its step, box (xlo, xhi, ylo, yhi, xy) and rows of numbers."""
    with open(path) as f:
        lines = f.read().splitlines()
    b = [lines[5].split(), lines[6].split()]
    xy = float(b[0][2])  # a triclinic dump gives the bounding box: xlo + min(0, xy), xhi + max(0, xy)
    box = (float(b[0][0]) - min(0.0, xy), float(b[0][1]) - max(0.0, xy), float(b[1][0]), float(b[1][1]), xy)
    start = next(i for i, l in enumerate(lines) if l.startswith(("ITEM: ATOMS", "ITEM: ENTRIES"))) + 1
    return int(lines[1]), box, [[float(x) for x in l.split()] for l in lines[start:] if l.strip()]


class Moduli:
    """E* of pair granular's hertz/material and of elfric's hertz for one material: both
    E/(2(1 − ν²)); granular's k_t for 'mindlin NULL': 8 G*, G* = E/(4(2 − ν)(1 + ν))."""

    def __init__(self, young, poisson):
        self.e_star = young / (2 * (1 - poisson * poisson))
        self.k_t = 8 * young / (4 * (2 - poisson) * (1 + poisson))


def snapshot(model, moduli, step, directory, ghost_tilt):
    """The contacts at one step: E_n, E_t, C = −Σ (l_i + l_j − r)(n × F_t)_z with l the torque's
    lever arms (elfric: the radii, so l_i + l_j − r = ζ; pair granular: r_i − ζ/2 and r_j − ζ/2,
    whose sum is r: C = 0), and the x force the periodic
    images exert, Σ k F_x (k = ±1: the partner is an image above or below), from each contact's
    geometry (ghosts are placed with ghost_tilt, the box of the step before)."""
    _, box, atoms = read_snapshot(os.path.join(directory, f"atoms.{step}"))
    _, _, contacts = read_snapshot(os.path.join(directory, f"contacts.{step}"))
    xlo, xhi, ylo, yhi, _ = box
    lx, ly = xhi - xlo, yhi - ylo
    by_id = {int(a[0]): a for a in atoms}
    out = {"En": 0.0, "Et": 0.0, "C": 0.0, "image_force": 0.0, "mismatch": 0.0, "ly": ly}
    for c in contacts:
        ai, aj = by_id[int(c[0])], by_id[int(c[1])]
        dist = c[2]
        k = round((ai[3] - aj[3]) / ly)
        dy = ai[3] - aj[3] - k * ly
        dx = ai[2] - aj[2] - k * ghost_tilt
        dx -= round(dx / lx) * lx
        # a wrong pairing of pair/local's and property/local's rows would be off by a diameter
        out["mismatch"] = max(out["mismatch"], abs(math.hypot(dx, dy) - dist))
        ri, rj = ai[1], aj[1]
        zeta = ri + rj - dist
        if zeta <= 0:
            continue
        radius = ri * rj / (ri + rj)
        out["En"] += 8.0 / 15.0 * moduli.e_star * math.sqrt(radius) * zeta ** 2.5
        if model == "elfric":  # p1 = F_x (force on i: F_n n − F_x t, t = ẑ × n), p6 = stored energy
            fx, stored = c[3], c[4]
            out["Et"] += stored
            n_cross_ft = -fx
            ft_x = fx * dy / dist
        else:  # p1, p2 = F_t on i, p4 = |F_t|; the model's own stored energy |F_t|²/(2 k_t a)
            fs1, fs2, fs = c[3], c[4], c[5]
            out["Et"] += fs * fs / (2 * moduli.k_t * math.sqrt(radius * zeta))
            n_cross_ft = (dx * fs2 - dy * fs1) / dist
            ft_x = fs1
        lever_excess = zeta if model == "elfric" else 0.0
        out["C"] -= lever_excess * n_cross_ft
        fn = 4.0 / 3.0 * moduli.e_star * math.sqrt(radius) * zeta ** 1.5
        out["image_force"] += k * (fn * dx / dist + ft_x)
    return out


def interpolated(at, s):
    """at[s] for a sampled quantity, linear between the samples around s."""
    if s in at:
        return at[s]
    keys = sorted(at)
    hi = next(k for k in keys if k > s)
    lo = max(k for k in keys if k < s)
    return at[lo] + (at[hi] - at[lo]) * (s - lo) / (hi - lo)


def load(a):
    """steps.txt and every snapshot of a.dir."""
    moduli = Moduli(a.E, a.nu)
    rows = read_steps(os.path.join(a.dir, "steps.txt"))
    snaps = {}
    for path in glob.glob(os.path.join(a.dir, "contacts.*")):
        s = int(path.rsplit(".", 1)[1])
        snaps[s] = snapshot(a.model, moduli, s, a.dir, rows[s - 1][TILT] if s >= 1 else 0.0)
    worst = max(v["mismatch"] for v in snaps.values())
    if worst > 1e-6:
        sys.exit(f"shear_energy: pair/local and property/local rows disagree: a distance is off by {worst:g}")
    return rows, snaps


def balance(rows, snaps, dt, steps_per_cycle, drop=""):
    """Per cycle: (cycle, terms, D, elfric's own work), and the worst difference of the boundary
    force from S and the virial to the one from the contacts. drop: a term left out (a control)."""
    ly = snaps[0]["ly"]
    C = {s: (0.0 if drop == "C" else v["C"]) for s, v in snaps.items()}

    def image_force_times_ly(s):
        """L_y Σ k F_x = Σ_i y_i F_x,i − W_yx, W_yx = W_xy + T − C (docs/lammps.md)."""
        r = rows[s]
        w_yx = (0 if drop == "virial" else r[W_XY]) + (0 if drop == "torque" else r[TORQUE]) - interpolated(C, s)
        return r[S_YFX] - w_yx

    # The same boundary force from each contact's geometry, at the sampled steps: checks the virial's
    # correction (T and C) wherever the contacts were dumped.
    identity = max((abs(image_force_times_ly(s) - ly * v["image_force"]) for s, v in snaps.items() if s >= 2), default=0)
    cycle_ends = [s for s in sorted(snaps) if s % steps_per_cycle == 0]
    out = []
    for s0, s1 in zip(cycle_ends, cycle_ends[1:]):
        span = range(s0 + 1, s1 + 1)
        terms = {
            "W": sum(rows[s][RATE] / ly * image_force_times_ly(s) for s in span) * dt,
            "J": sum(rows[s][JUMP] for s in span),
            "K": rows[s1][KE] - rows[s0][KE],
            "Krot": rows[s1][KROT] - rows[s0][KROT],
            "En": snaps[s1]["En"] - snaps[s0]["En"],
            "Et": snaps[s1]["Et"] - snaps[s0]["Et"],
        }
        used = {k: (0.0 if k == drop else v) for k, v in terms.items()}
        d = used["W"] + used["J"] - used["K"] - used["Krot"] - used["En"] - used["Et"]
        out.append((s1 // steps_per_cycle, terms, d, rows[s1][OWN] - rows[s0][OWN]))
    return out, identity


def misses(cycles, tol):
    """The cycles whose balance misses elfric's own work by more than tol (relative)."""
    return [c for c, _, d, own in cycles if not abs(d - own) <= tol * abs(own)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("model")
    ap.add_argument("--E", type=float, default=1e7)
    ap.add_argument("--nu", type=float, default=0.3)
    ap.add_argument("--dt", type=float, default=2e-6)
    ap.add_argument("--steps-per-cycle", type=int, default=2000)
    ap.add_argument("--table", action="store_true", help="markdown rows")
    ap.add_argument("--check", type=float, default=None)
    ap.add_argument("--drop", choices=["W", "J", "K", "Krot", "En", "Et", "virial", "torque", "C"])
    a = ap.parse_args()
    rows, snaps = load(a)
    cycles, identity = balance(rows, snaps, a.dt, a.steps_per_cycle, a.drop or "")
    elfric = a.model == "elfric"
    if a.table:
        own_head = (" elfric's own work |", " ---: |") if elfric else ("", "")
        print("| cycle | W | J | ΔK | ΔK_rot | ΔE_n | ΔE_t | D (balance) |" + own_head[0])
        print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |" + own_head[1])
    else:
        print(f"boundary force from S, W_xy, T, C against the contacts' own: worst difference {identity:.2e} N m")
    for c, t, d, own in cycles:
        own_text = f"{own:.6g}" if elfric else "-"
        if a.table:
            own_cell = f" {own_text} |" if elfric else ""
            print(f"| {c} | {t['W']:.4g} | {t['J']:.3g} | {t['K']:.4g} | {t['Krot']:.4g} | {t['En']:.5g} | {t['Et']:.4g} "
                  f"| {d:.5g} |{own_cell}")
        else:
            rel = f" (D - own)/own {(d - own) / own:.2e}" if elfric and own != 0 else ""
            print(f"cycle {c}: " + " ".join(f"{k} {v:.6g}" for k, v in t.items()) + f" D {d:.6g} own {own_text}{rel}")
    if a.check is not None:
        if not elfric:
            sys.exit("shear_energy: --check needs elfric's own friction work")
        failed = misses(cycles, a.check)
        if failed:
            sys.exit(f"shear_energy: the balance misses elfric's friction work by more than {a.check:g} in cycles {failed}")
        print(f"every cycle within {a.check:g}")


if __name__ == "__main__":
    main()
