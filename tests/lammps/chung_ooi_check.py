#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""elfric-lammps against `elfric chung-ooi` on tests 1 to 8 of Chung & Ooi (2011).

Usage: chung_ooi_check.py ELFRIC ELFRIC_LAMMPS INPUT [--table] [--steps N] [--points N] [--dimension 2|3]

For each case, `elfric chung-ooi --test T --material M --steps N --points P` gives the scene's CSV
rows and lammps/examples/chung_ooi.in runs the same bodies, material, velocities, spins, friction
and restitution (`pair_coeff ... restitution e`; a rigid plane as a frozen atom, `plane 2`) with the
scene's time step. From a dump of every step the checker measures what the CSV reports (tests 1, 2:
contact duration, largest overlap, peak force, e_out; test 3: e_out, duration, peak force; test 4:
tangential restitution, spin, rebound angle, e_out; test 5: the recoil (slip after)/(f v_n after)
and the spin R omega/(f v_n); test 7: both spheres' tangential velocity and spin after; tests 6 and
8: beta = -(slip after)/(slip before) and tan recoil, test 8 also with `tension clip`), plus e_out
against the prescribed e in tests 5 to 8, and fails if a difference exceeds its tolerance
(TOLERANCES, with the reason for each). --steps N (default 2000) sets the steps per contact
duration of both, --points P (2, 3, 5, 9 or 17; default 5) the rows of tests 5 to 8 (tests 3 and 4:
two rows each); --table prints the Markdown table of docs/chung_ooi.md. --dimension 3 runs the same
motions (all in the xy plane) with spheres in 3D: the two-component engine and its contact frame,
held to the same tolerances as the scalar engine of --dimension 2 (the default).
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
             "copper": (1.2e11, 0.35, 8900), "nylon": (2.5e9, 0.40, 1000), "al-oxide": (380e9, 0.23, 4000),
             "mg-alloy": (40e9, 0.35, 1800), "steel": (208e9, 0.30, 7850), "polyethylene": (1e9, 0.40, 1400)}
# Each case: the test and material, radii of a and b, normal speeds of a and b, friction, restitution
# (None: each row's e_in, test 3), whether b's contact point moves with a's (spinb 1, test 7) or b
# does not spin (0), the damping's tension mode (allow: Tsuji's model, the default of both; clip:
# max(0, F_e + F_d)), and whether b is a rigid plane (tests 2 to 6: a frozen atom 10^3 (test 2:
# normal only, where round-off in |x_a - x_b| grows with its size), 10^4 (tests 3, 4, 6) or 10^6
# (test 5: its centre slides fastest, see TOLERANCES) times a's radius, `pair_coeff ... plane 2`;
# its mass is not used). Tests 4 and 5 give the centre's speed along the plane, tests 6 to 8 spin.
CASES = [
    dict(test=1, material="glass", ra=0.01, rb=0.01, va=10, vb=-10, f=0, e=1),
    dict(test=1, material="limestone", ra=0.01, rb=0.01, va=10, vb=-10, f=0, e=1),
    dict(test=2, material="mg-alloy", ra=0.1, rb=100, va=0.2, vb=0, f=0, e=1, plane=True),
    dict(test=3, material="al-oxide", ra=0.0025, rb=25, va=3.9, vb=0, f=0, e=None, plane=True),
    dict(test=4, material="al-oxide", ra=0.0025, rb=25, va=3.9, vb=0, f=0.092, e=0.98, plane=True),
    dict(test=5, material="steel", ra=0.01, rb=1e4, va=5, vb=0, f=0.3, e=1, plane=True),
    dict(test=5, material="polyethylene", ra=0.01, rb=1e4, va=5, vb=0, f=0.3, e=1, plane=True),
    dict(test=6, material="al-alloy", ra=0.1, rb=1000, va=0.2, vb=0, f=0.4, e=0.5, plane=True),
    dict(test=6, material="nylon", ra=0.1, rb=1000, va=0.2, vb=0, f=0.4, e=0.5, plane=True),
    dict(test=7, material="al-alloy", ra=0.1, rb=0.1, va=0.2, vb=-0.2, f=0.4, e=0.5, spinb=1),
    dict(test=8, material="al-alloy", ra=0.1, rb=0.5, va=0.2, vb=0, f=0.4, e=0.5),
    dict(test=8, material="nylon", ra=0.1, rb=0.5, va=0.2, vb=0, f=0.4, e=0.5),
    dict(test=8, material="al-alloy", ra=0.1, rb=0.5, va=0.2, vb=0, f=0.4, e=0.5, tension="clip"),
]
# Largest accepted |LAMMPS - scene| per quantity, and why. `elfric chung-ooi` prints 10 significant
# digits, so a relative 1e-9 is the CSV's own resolution (rounding up to 5e-10 for a leading 1).
# Tests 1 and 2 are elastic: both integrate the same velocity-Verlet positions, and only round-off
# and LAMMPS's geometry (the overlap r_a + r_b - |x_a - x_b|) separate them: agreement to the CSV's
# digits (test 2 so checks the plane's E*, R* and M_n exactly). With damping (tests 3, 4, 7, 8) LAMMPS's force takes the half-step approach rate (velocity
# Verlet, as LAMMPS's own granular styles), the scene the end-of-step one (trapezoidal, solved
# exactly): both consistent, they differ by O(dt) (measured: beta_out 1.3e-3, 6.8e-4, 1.9e-4 at 1000,
# 2000, 8000 steps). Test 8's normal also turns as the centres move sideways (LAMMPS's geometry;
# the scene keeps n fixed): a floor of about 4e-5 (Al alloy) and 8e-5 (nylon) in e_out measured
# along the initial normal. Test 4's plane is a sphere of 10^4 R: sliding over it turns the normal
# by (tangential displacement)/(10^4 R), which the centre's speed v_t turns into e_out at about
# v_t^2 t_c/(10^4 R v_n) = 1.7e-5 at 85 deg (1.7e-4 with 10^3 R: measured both). tan_recoil = beta
# tan(theta_in)/e: at 65 deg 4.3 times beta's difference. Test 5 is elastic (e = 1) but its centre
# slides at up to 20 f v_n = 30 m/s: over a plane of 10^4 R the normal would turn enough to move
# e_out by 6e-5 (steel) and 2.6e-4 (polyethylene, measured), so its plane is 10^6 R: e_out within
# v_t^2 t_c/(10^6 R v_n) = 7e-7 and 2.8e-6 (measured 6.2e-7, 2.6e-6), entering the recoil through
# v_n after (13 x 2.6e-6 at x = 20). Its recoil and spin keep a floor of 2-4e-5 at x = 1 (partial
# slip) that the time step does not remove (spin 9.4e-6, 2.7e-5, 2.4e-5, 2.3e-5 at 200, 1000, 2000,
# 4000 steps) and the plane (10^5-10^7 R) does not move, as test 4's spin (2e-5 relative): not
# explained, bounded here. Test 6 is test 8 on a plane: the same
# O(dt) of the damping (measured beta_out <= 6.5e-4, tan_recoil <= 1.6e-3).
TOLERANCES = {
    "duration": 1e-9, "max_overlap": 1e-9, "max_force": 1e-9, "e_out": 1e-9,  # relative, tests 1, 2
    "duration_damped": 2e-3, "max_force_damped": 2e-3,  # relative, test 3 (measured <= 1.6e-4, 6.6e-4)
    "e_out_damped": 1e-3,  # absolute: against the scene's e_out (tests 3, 4) or the prescribed e (7, 8)
    "vt_out": 1e-12,       # m/s, test 7: no relative slip, both exactly 0
    "omega_out": 1e-9,     # relative, test 7: the spins leave unchanged
    "tangential_restitution": 1e-4, "omega_out_4": 5e-4, "rebound_angle_deg": 0.01,  # test 4 (omega relative, angle in degrees)
    "beta_out": 2e-3,      # absolute, tests 6, 8 (normalised by the slip before; measured <= 7.9e-4)
    "tan_recoil": 5e-3,    # absolute, tests 6, 8 (measured <= 1.8e-3)
    "e_out_5": 1e-5,       # absolute, test 5 against e = 1 (the plane's curvature: measured <= 2.6e-6)
    "recoil_5": 2e-4, "spin_5": 2e-4,  # absolute, test 5, normalised by f v_n (measured <= 4.4e-5, 2.4e-5)
}


def scene_rows(elfric, case, steps, points):
    out = subprocess.run([elfric, "chung-ooi", "--test", str(case["test"]), "--material", case["material"],
                          "--steps", str(steps), "--points", str(points), "--tension", case.get("tension", "allow")],
                         check=True, capture_output=True, text=True).stdout
    lines = [line for line in out.splitlines() if line and not line.startswith("#")]
    return [{k: (v if k == "material" else float(v)) for k, v in row.items()} for row in csv.DictReader(io.StringIO("\n".join(lines)))]


def scene_time_step(E, nu, case, ma, mb, vn, steps):
    """The scene's dt: 2.943 zeta0/V/steps, zeta0 = (15 M V^2/(16 K 3/4))^(2/5), K = (4/3) E* sqrt(R*)
    (Johnson 1985 eq. 11.24); a plane: E* = E/(1 - nu^2), R* = R_a, M = m_a."""
    ra, rb = case["ra"], case["rb"]
    if case.get("plane"):
        estar, rstar, mn = E / (1 - nu * nu), ra, ma
    else:
        estar, rstar, mn = E / (2 * (1 - nu * nu)), ra * rb / (ra + rb), ma * mb / (ma + mb)
    stiffness = 4.0 / 3.0 * estar * math.sqrt(rstar)
    zeta0 = (15 * mn * vn * vn / (16 * stiffness * 0.75)) ** 0.4
    return 2.943 * zeta0 / vn / steps


def read_dump(path):
    """[step][atom id] = (x, y, vx, vy, omegaz, fx, fy, z, vz, fz, omegax, omegay) of every dumped step."""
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
    for f in frames[:end]:  # the force on a along -n (fix freeze zeroes a plane's own force)
        r = math.hypot(f[j][0] - f[i][0], f[j][1] - f[i][1])
        normal_force.append(-(f[i][5] * (f[j][0] - f[i][0]) + f[i][6] * (f[j][1] - f[i][1])) / r)
    a0, b0, a, b = frames[0][i], frames[0][j], frames[-1][i], frames[-1][j]
    # every motion and force lies in the xy plane: z, v_z, F_z, omega_x, omega_y stay exactly 0
    out_of_plane = max(abs(v) for f in frames for atom in (i, j) for v in f[atom][7:12])
    return {"out_of_plane": out_of_plane, "duration": (end - 1 + overlap[end - 1] / (overlap[end - 1] - overlap[end])) * dt,
            "max_overlap": max(overlap[:end]), "max_force": max(normal_force),
            "e_out": -(a[2] - b[2]) / (a0[2] - b0[2]), "vn_a": a[2], "ut_in": a0[3],
            "vt_a": a[3], "spin_a": ra * a[4], "vt_b": b[3], "spin_b": -rb * b[4],  # contact-point speeds R omega along t
            "spin_in": ra * a0[4], "slip_in": (a0[3] + ra * a0[4]) - (b0[3] - rb * b0[4]), "slip_out": (a[3] + ra * a[4]) - (b[3] - rb * b[4])}


def run_lammps(lammps, script, values, workdir):
    """Run the input with -var NAME VALUE... (a list: an index variable of several values)."""
    dump = os.path.join(workdir, "chung_ooi.dump")
    args = [lammps, "-in", script, "-log", "none", "-var", "dump", dump]
    for k, v in values.items():
        args += ["-var", k] + [repr(x) if isinstance(x, float) else str(x) for x in (v if isinstance(v, list) else [v])]
    done = subprocess.run(args, cwd=os.path.dirname(script), capture_output=True, text=True)
    if done.returncode != 0 or "ERROR" in done.stdout:  # the input's own checks print ERROR and quit
        raise RuntimeError(f"{' '.join(args)}: exit {done.returncode}\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
    frames = read_dump(dump)
    os.remove(dump)
    return frames


def lammps_pairs(lammps, script, case, rows, steps, points, dim, workdir):
    """The measured pairs, one per scene row: tests 5 to 8 all rows in one run (one time step), the
    others one run per row (its own e or normal speed, so its own time step)."""
    E, nu, rho = MATERIALS[case["material"]]
    ra, rb, va, vb, test = case["ra"], case["rb"], case["va"], case["vb"], case["test"]
    ma, mb = (rho * 4.0 / 3.0 * math.pi * r ** 3 for r in (ra, rb))
    common = {"E": E, "nu": nu, "f": case["f"], "tension": case.get("tension", "allow"), "Ra": ra, "Rb": rb,
              "ma": ma, "mb": mb, "vb": vb, "spinb": case.get("spinb", 0), "plane": int(case.get("plane", False)),
              "steps": int(1.6 * steps), "dim": dim}
    dt = scene_time_step(E, nu, case, ma, mb, va - vb, steps)
    if test == 5:  # the rows' centre speeds v_t = x f v_n, one pair each (utlist), no spin
        uts = [row["vt_over_f_vn"] * case["f"] * va for row in rows]
        frames = run_lammps(lammps, script, dict(common, e=case["e"], va=va, ut=uts, utlist=1, npairs=len(rows), dt=dt), workdir)
        return [measure_pair(frames, 2 * k - 1, 2 * k, ra, rb, dt) for k in range(1, len(rows) + 1)]
    if test in (6, 7, 8):  # the scene's --points picks the sweep's indices k*16/(points - 1) of 5, 10, ..., 85 degrees
        frames = run_lammps(lammps, script, dict(common, e=case["e"], va=va, npairs=points, theta0=5,
                                                 dtheta=80 // (points - 1), dt=dt), workdir)
        return [measure_pair(frames, 2 * k - 1, 2 * k, ra, rb, dt) for k in range(1, points + 1)]
    out = []
    for row in rows:
        e = row["e_in"] if test == 3 else case["e"]
        angle = math.radians(row["incidence_deg"]) if test == 4 else 0.0
        vn, ut = va * math.cos(angle), va * math.sin(angle)
        dt = scene_time_step(E, nu, case, ma, mb, vn - vb, steps)
        longer = {"steps": int(4.1 * steps)} if e < 0.2 else {}  # heavy damping holds on longest (the scene allows 4x)
        frames = run_lammps(lammps, script, dict(common, e=e, va=vn, ut=ut, npairs=1, dt=dt, **longer), workdir)
        out.append(measure_pair(frames, 1, 2, ra, rb, dt))
    return out


def relative(got, want):
    return abs(got / want - 1) if want != 0 else abs(got)


def check_incidence(case, row, m):
    """Tests 6 to 8: LAMMPS's slip before is the row's (from the row's own parameter)."""
    slip = case["va"] * (row["omega_in"] * case["ra"] / case["va"] if case["test"] == 7 else row["tan_incidence"])
    if abs(m["slip_in"] - (0 if case["test"] == 7 else slip)) > 1e-9 * slip or abs(m["spin_in"] - slip) > 1e-9 * slip:
        raise RuntimeError(f"test {case['test']}: LAMMPS's slip {m['slip_in']!r} and spin {m['spin_in']!r} are not the scene's row {row}")


def check_sliding(case, row, m):
    """Test 5: LAMMPS's centre speed before is the row's x f v_n, with no spin."""
    ut = row["vt_over_f_vn"] * case["f"] * case["va"]
    if abs(m["ut_in"] - ut) > 1e-12 * ut or m["spin_in"] != 0:
        raise RuntimeError(f"test 5: LAMMPS's centre speed {m['ut_in']!r} and spin {m['spin_in']!r} are not the scene's row {row}")


def compare_row(case, row, m):
    """[(quantity, scene value, LAMMPS value, difference, tolerance)] of one row."""
    return [("out_of_plane", 0.0, m["out_of_plane"], m["out_of_plane"], 0.0)] + compare_scene(case, row, m)


def compare_scene(case, row, m):
    test, e, T = case["test"], case["e"], TOLERANCES
    if test in (1, 2):
        return [(q, row[q], m[q], relative(m[q], row[q]), T[q]) for q in ("duration", "max_overlap", "max_force", "e_out")]
    if test == 3:
        return [("e_out", row["e_out"], m["e_out"], abs(m["e_out"] - row["e_out"]), T["e_out_damped"]),
                ("duration", row["duration"], m["duration"], relative(m["duration"], row["duration"]), T["duration_damped"]),
                ("max_force", row["max_force"], m["max_force"], relative(m["max_force"], row["max_force"]), T["max_force_damped"])]
    if test == 4:
        et = m["vt_a"] / m["ut_in"]
        angle = math.degrees(math.atan(m["slip_out"] / -m["vn_a"]))
        omega = m["spin_a"] / case["ra"]
        return [("tangential_restitution", row["tangential_restitution"], et, abs(et - row["tangential_restitution"]),
                 T["tangential_restitution"]),
                ("omega_out", row["omega_out"], omega, relative(omega, row["omega_out"]), T["omega_out_4"]),
                ("rebound_angle_deg", row["rebound_angle_deg"], angle, abs(angle - row["rebound_angle_deg"]), T["rebound_angle_deg"]),
                ("e_out", row["e_out"], m["e_out"], abs(m["e_out"] - row["e_out"]), T["e_out_damped"])]
    out = [("e_out", e, m["e_out"], abs(m["e_out"] - e), T["e_out_5"] if test == 5 else T["e_out_damped"])]
    if test == 5:
        check_sliding(case, row, m)
        recoil, spin = m["slip_out"] / (case["f"] * -m["vn_a"]), m["spin_a"] / (case["f"] * case["va"])
        return out + [("recoil_vst_over_f_vcn", row["recoil_vst_over_f_vcn"], recoil,
                       abs(recoil - row["recoil_vst_over_f_vcn"]), T["recoil_5"]),
                      ("spin_r_omega_over_f_vn", row["spin_r_omega_over_f_vn"], spin,
                       abs(spin - row["spin_r_omega_over_f_vn"]), T["spin_5"])]
    check_incidence(case, row, m)
    if test == 7:
        for side in ("a", "b"):
            got = m[f"spin_{side}"] / case["ra"]
            out.append((f"vt_out_{side}", row[f"vt_out_{side}"], m[f"vt_{side}"], abs(m[f"vt_{side}"] - row[f"vt_out_{side}"]), T["vt_out"]))
            out.append((f"omega_out_{side}", row[f"omega_out_{side}"], got, relative(got, row[f"omega_out_{side}"]), T["omega_out"]))
        return out
    beta, recoil = -m["slip_out"] / m["slip_in"], m["slip_out"] / (e * (case["va"] - case["vb"]))
    return out + [("beta_out", row["beta_out"], beta, abs(beta - row["beta_out"]), T["beta_out"]),
                  ("tan_recoil", row["tan_recoil"], recoil, abs(recoil - row["tan_recoil"]), T["tan_recoil"])]


def main():
    elfric, lammps, script = (os.path.abspath(p) for p in sys.argv[1:4])
    opts = sys.argv[4:]
    steps = int(opts[opts.index("--steps") + 1]) if "--steps" in opts else 2000
    points = int(opts[opts.index("--points") + 1]) if "--points" in opts else 5
    dim = int(opts[opts.index("--dimension") + 1]) if "--dimension" in opts else 2
    if dim not in (2, 3):
        print(f"--dimension {dim}: must be 2 or 3")
        return 2
    if points < 2 or 16 % (points - 1):
        print(f"--points {points}: must be 2, 3, 5, 9 or 17 (evenly spaced incidences of the 5-degree sweep)")
        return 2
    table, ok = [], True
    with tempfile.TemporaryDirectory() as workdir:
        for case in CASES:
            # tests 2 to 4 run one LAMMPS input per row (each start costs about 0.5 s, mostly MPI's):
            # two rows each, test 3 at e = 0.05 and 0.5, test 4 at 5 deg (partial slip) and 85 deg (sliding);
            # tests 5 to 8 share v_n across rows, so one run takes all --points rows
            if case["test"] == 3:
                rows = [r for r in scene_rows(elfric, case, steps, 0) if r["e_in"] in (0.05, 0.5)]
            else:
                rows = scene_rows(elfric, case, steps, 2 if case["test"] == 4 else points)
            measured = lammps_pairs(lammps, script, case, rows, steps, points, dim, workdir)
            worst = {}
            for row, m in zip(rows, measured):
                for q, s, g, d, tol in compare_row(case, row, m):
                    ok = ok and d <= tol
                    if d > worst.get(q, (-1,))[0]:
                        worst[q] = (d, tol, s, g)
            name = case["material"] + (" (clip)" if case.get("tension") == "clip" else "")
            for q, (d, tol, s, g) in worst.items():
                table.append((case["test"], name, q, s, g, d, tol))
                print(f"test {case['test']} {name:16} {q:22} largest difference {d:.2e} (tolerance {tol:g}; scene {s:.9g}, LAMMPS {g:.9g})")
    if "--table" in opts:
        print("| test | material | quantity | scene | elfric-lammps | largest difference | tolerance |")
        print("| ---: | --- | --- | ---: | ---: | ---: | ---: |")
        for t, name, q, s, g, d, tol in table:
            print(f"| {t} | {name} | {q} | {s:.7g} | {g:.7g} | {d:.1e} | {tol:g} |")
    print("all within tolerance" if ok else "FAILED: a difference exceeds its tolerance")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
