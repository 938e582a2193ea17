#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""elfric-lammps against `elfric chung-ooi` on the two-sphere tests 1, 7 and 8 of Chung & Ooi (2011).

Usage: chung_ooi_check.py ELFRIC ELFRIC_LAMMPS INPUT [--table] [--steps N] [--points N]

For each case, `elfric chung-ooi --test T --material M --steps N --points P` gives the scene's CSV
rows and lammps/examples/chung_ooi.in runs the same bodies, material, velocities, spins, friction
and restitution (`pair_coeff ... restitution e`) with the scene's time step, one pair per row. From
a dump of every step the checker measures what the CSV reports (test 1: contact duration, largest
overlap, peak force, e_out; test 7: both spheres' tangential velocity and spin after; test 8:
beta = -(slip after)/(slip before) and tan recoil, also with `tension clip`), plus e_out against the
prescribed e in tests 7 and 8, and fails if a difference exceeds its tolerance (TOLERANCES, with the
reason for each). --steps N (default 2000) sets the steps per contact duration of both, --points P
(2, 3, 5, 9 or 17; default 5) the incidences of tests 7 and 8; --table prints the Markdown table of
docs/chung_ooi.md.
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile

# The scene's materials (models/chung_ooi.cpp): E, nu, density.
MATERIALS = {"glass": (48e9, 0.20, 2800), "limestone": (20e9, 0.25, 2500), "al-alloy": (70e9, 0.33, 2700),
             "copper": (1.2e11, 0.35, 8900), "nylon": (2.5e9, 0.40, 1000)}
# Each case: test, material, radii of a and b, normal velocities of a and b, friction, restitution,
# whether b's contact point moves with a's (test 7, 1) or b does not spin (0), and the tension mode
# of the damping (allow: Tsuji's model, the default of both; clip: max(0, F_e + F_d)).
CASES = [
    (1, "glass", 0.01, 0.01, 10, -10, 0, 1, 0, "allow"),
    (1, "limestone", 0.01, 0.01, 10, -10, 0, 1, 0, "allow"),
    (7, "al-alloy", 0.1, 0.1, 0.2, -0.2, 0.4, 0.5, 1, "allow"),
    (8, "al-alloy", 0.1, 0.5, 0.2, 0, 0.4, 0.5, 0, "allow"),
    (8, "nylon", 0.1, 0.5, 0.2, 0, 0.4, 0.5, 0, "allow"),
    (8, "al-alloy", 0.1, 0.5, 0.2, 0, 0.4, 0.5, 0, "clip"),
]
# Largest accepted |LAMMPS - scene| per quantity, and why. `elfric chung-ooi` prints 10 significant
# digits, so a relative 1e-9 is the CSV's own resolution (rounding up to 5e-10 for a leading 1).
# Test 1 is elastic: both integrate the same velocity-Verlet positions, and only round-off and
# LAMMPS's geometry (the overlap r_a + r_b - |x_a - x_b|) separate them: agreement to the CSV's
# digits. With damping (tests 7, 8) LAMMPS's force takes the half-step approach rate (velocity
# Verlet, as LAMMPS's own granular styles), the scene the end-of-step one (trapezoidal, solved
# exactly): both consistent, they differ by O(dt) (measured: beta_out 1.3e-3, 6.8e-4, 1.9e-4 at 1000,
# 2000, 8000 steps). Test 8's normal also turns as the centres move sideways (LAMMPS's geometry;
# the scene keeps n fixed): a floor of about 4e-5 (Al alloy) and 8e-5 (nylon) in e_out measured
# along the initial normal. tan_recoil = beta tan(theta_in)/e: at 65 deg 4.3 times beta's difference.
TOLERANCES = {
    "duration": 1e-9, "max_overlap": 1e-9, "max_force": 1e-9, "e_out": 1e-9,  # relative, test 1
    "e_out_damped": 1e-3,  # |e_out - e|, tests 7, 8 (measured <= 1.0e-4; the scene's own: 8e-5 at 2000 steps)
    "vt_out": 1e-12,       # m/s, test 7: no relative slip, both exactly 0
    "omega_out": 1e-9,     # relative, test 7: the spins leave unchanged
    "beta_out": 2e-3,      # absolute, test 8 (normalised by the slip before; measured <= 7.9e-4)
    "tan_recoil": 5e-3,    # absolute, test 8 (measured <= 1.8e-3)
}


def scene_rows(elfric, case, steps, points):
    test, material, tension = case[0], case[1], case[9]
    out = subprocess.run([elfric, "chung-ooi", "--test", str(test), "--material", material, "--steps", str(steps),
                          "--points", str(points), "--tension", tension], check=True, capture_output=True, text=True).stdout
    lines = [line for line in out.splitlines() if line and not line.startswith("#")]
    return [{k: (v if k == "material" else float(v)) for k, v in row.items()} for row in csv.DictReader(io.StringIO("\n".join(lines)))]


def scene_time_step(E, nu, ra, rb, ma, mb, vn, steps):
    """The scene's dt: 2.943 zeta0/V/steps, zeta0 = (15 M V^2/(16 E* sqrt(R*)))^(2/5) (Johnson 1985 eq. 11.24)."""
    estar, rstar, mn = E / (2 * (1 - nu * nu)), ra * rb / (ra + rb), ma * mb / (ma + mb)
    stiffness = 4.0 / 3.0 * estar * math.sqrt(rstar)
    zeta0 = (15 * mn * vn * vn / (16 * stiffness * 0.75)) ** 0.4
    return 2.943 * zeta0 / vn / steps


def read_dump(path):
    """[step][atom id] = (x, y, vx, vy, omegaz, fx, fy) of every dumped step."""
    frames, lines = [], open(path).read().split("ITEM: TIMESTEP\n")[1:]
    for block in lines:
        body = block.split("ITEM: ATOMS")[1].splitlines()[1:]
        frame = {}
        for row in body:
            cols = row.split()
            frame[int(cols[0])] = tuple(map(float, cols[1:]))
        frames.append(frame)
    return frames


def measure_pair(frames, i, j, ra, rb, dt):
    """Duration (the crossing of zero overlap within the last step, as the scene), largest overlap
    and normal force, and the motion after, in the scene's frame (n = +x from a to b, t = +y)."""
    overlap = [ra + rb - math.hypot(f[j][0] - f[i][0], f[j][1] - f[i][1]) for f in frames]
    end = next((k for k in range(1, len(frames)) if overlap[k] <= 0), None)
    if end is None:
        raise RuntimeError(f"pair {i},{j}: still in contact after {len(frames) - 1} steps")
    normal_force = []
    for f in frames[:end]:
        r = math.hypot(f[j][0] - f[i][0], f[j][1] - f[i][1])
        normal_force.append((f[j][5] * (f[j][0] - f[i][0]) + f[j][6] * (f[j][1] - f[i][1])) / r)  # on b along n
    a0, b0, a, b = frames[0][i], frames[0][j], frames[-1][i], frames[-1][j]
    return {"duration": (end - 1 + overlap[end - 1] / (overlap[end - 1] - overlap[end])) * dt,
            "max_overlap": max(overlap[:end]), "max_force": max(normal_force),
            "e_out": -(a[2] - b[2]) / (a0[2] - b0[2]),
            "vt_a": a[3], "spin_a": ra * a[4], "vt_b": b[3], "spin_b": -rb * b[4],  # contact-point speeds R omega along t
            "spin_in": ra * a0[4], "slip_in": (a0[3] + ra * a0[4]) - (b0[3] - rb * b0[4]), "slip_out": (a[3] + ra * a[4]) - (b[3] - rb * b[4])}


def lammps_pairs(lammps, script, case, steps, points, workdir):
    test, name, ra, rb, va, vb, f, e, spinb, tension = case
    E, nu, rho = MATERIALS[name]
    ma, mb = (rho * 4.0 / 3.0 * math.pi * r ** 3 for r in (ra, rb))
    dt = scene_time_step(E, nu, ra, rb, ma, mb, va - vb, steps)
    # the scene's --points picks the sweep's indices k*16/(points - 1) of 5, 10, ..., 85 degrees
    npairs = 1 if test == 1 else points
    dump = os.path.join(workdir, f"t{test}-{name}-{tension}.dump")
    vars_ = {"E": E, "nu": nu, "f": f, "e": e, "tension": tension, "Ra": ra, "Rb": rb, "ma": ma, "mb": mb, "va": va, "vb": vb,
             "spinb": spinb, "npairs": npairs, "theta0": 0 if test == 1 else 5, "dtheta": 0 if test == 1 else 80 // (points - 1), "dt": dt,
             "steps": int(1.6 * steps), "dump": dump}
    args = [lammps, "-in", script, "-log", "none", "-screen", "none"]
    for k, v in vars_.items():
        args += ["-var", k, repr(v) if isinstance(v, float) else str(v)]
    subprocess.run(args, check=True, cwd=os.path.dirname(script))
    frames = read_dump(dump)
    os.remove(dump)
    return [measure_pair(frames, 2 * k - 1, 2 * k, ra, rb, dt) for k in range(1, npairs + 1)], e


def compare(case, scene, measured, e):
    """[(quantity, scene value, LAMMPS value, difference, tolerance)] of one case."""
    test = case[0]
    out = []
    for row, m in zip(scene, measured):
        if test != 1:  # the same incidence: the slip before, from the row's own parameter
            slip = case[4] * (row["omega_in"] * case[2] / case[4] if test == 7 else row["tan_incidence"])
            if abs(m["slip_in"] - (0 if test == 7 else slip)) > 1e-9 * slip or abs(m["spin_in"] - slip) > 1e-9 * slip:
                raise RuntimeError(f"test {test}: LAMMPS's slip {m['slip_in']!r} and spin {m['spin_in']!r} are not the scene's row {row}")
        if test == 1:
            for q in ("duration", "max_overlap", "max_force", "e_out"):
                out.append((q, row[q], m[q], abs(m[q] / row[q] - 1), TOLERANCES[q]))
            continue
        out.append(("e_out", e, m["e_out"], abs(m["e_out"] - e), TOLERANCES["e_out_damped"]))
        if test == 7:
            radius = case[2]
            out.append(("vt_out_a", row["vt_out_a"], m["vt_a"], abs(m["vt_a"] - row["vt_out_a"]), TOLERANCES["vt_out"]))
            out.append(("vt_out_b", row["vt_out_b"], m["vt_b"], abs(m["vt_b"] - row["vt_out_b"]), TOLERANCES["vt_out"]))
            for side in ("a", "b"):
                got = m[f"spin_{side}"] / radius
                out.append((f"omega_out_{side}", row[f"omega_out_{side}"], got, abs(got / row[f"omega_out_{side}"] - 1),
                            TOLERANCES["omega_out"]))
        else:
            vn = case[4] - case[5]
            beta, recoil = -m["slip_out"] / m["slip_in"], m["slip_out"] / (e * vn)
            out.append(("beta_out", row["beta_out"], beta, abs(beta - row["beta_out"]), TOLERANCES["beta_out"]))
            out.append(("tan_recoil", row["tan_recoil"], recoil, abs(recoil - row["tan_recoil"]), TOLERANCES["tan_recoil"]))
    return out


def main():
    elfric, lammps, script = (os.path.abspath(p) for p in sys.argv[1:4])
    opts = sys.argv[4:]
    steps = int(opts[opts.index("--steps") + 1]) if "--steps" in opts else 2000
    points = int(opts[opts.index("--points") + 1]) if "--points" in opts else 5
    if points < 2 or 16 % (points - 1):
        print(f"--points {points}: must be 2, 3, 5, 9 or 17 (evenly spaced incidences of the 5-degree sweep)")
        return 2
    table, ok = [], True
    with tempfile.TemporaryDirectory() as workdir:
        for case in CASES:
            scene = scene_rows(elfric, case, steps, points)
            measured, e = lammps_pairs(lammps, script, case, steps, points, workdir)
            if len(scene) != len(measured):
                print(f"test {case[0]} {case[1]}: {len(scene)} scene rows, {len(measured)} LAMMPS pairs")
                return 1
            worst = {}
            for q, s, g, d, tol in compare(case, scene, measured, e):
                ok = ok and d <= tol
                if d > worst.get(q, (-1,))[0]:
                    worst[q] = (d, tol, s, g)
            for q, (d, tol, s, g) in worst.items():
                name = case[1] + (" (clip)" if case[9] == "clip" else "")
                table.append((case[0], name, q, s, g, d, tol))
                print(f"test {case[0]} {name:16} {q:12} largest difference {d:.2e} (tolerance {tol:g}; scene {s:.9g}, LAMMPS {g:.9g})")
    if "--table" in opts:
        print("| test | material | quantity | scene | elfric-lammps | largest difference | tolerance |")
        print("| ---: | --- | --- | ---: | ---: | ---: | ---: |")
        for t, name, q, s, g, d, tol in table:
            print(f"| {t} | {name} | {q} | {s:.7g} | {g:.7g} | {d:.1e} | {tol:g} |")
    print("all within tolerance" if ok else "FAILED: a difference exceeds its tolerance")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
