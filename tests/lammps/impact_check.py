#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""elfric-lammps against elfric's own oblique-impact scene, psi_in = 0.25 ... 8.

Usage: impact_check.py scene ELFRIC ELFRIC_LAMMPS INPUT [--table]
       impact_check.py winkler ELFRIC ELFRIC_LAMMPS INPUT INPUT_3D
       impact_check.py scene3d ELFRIC ELFRIC_LAMMPS INPUT_3D
       impact_check.py exact ELFRIC ELFRIC_LAMMPS INPUT
       impact_check.py exact3d ELFRIC ELFRIC_LAMMPS INPUT_3D
       impact_check.py merge ELFRIC ELFRIC_LAMMPS INPUT
       impact_check.py mpi ELFRIC_LAMMPS INPUT MPIRUN [NAME=VALUE ...]
       impact_check.py restart ELFRIC_LAMMPS INPUT [NAME=VALUE ...]
       impact_check.py restart_stamp ELFRIC_LAMMPS INPUT
scene: runs `elfric impact --bodies equal` (two equal steel spheres, Hertz, f = 0.3, capacity 16) and
lammps/examples/impact.in with the same law, f, kappa, masses and time step, and fails unless
psi_out agrees to 1e-6 at every incidence. --table also runs LAMMPS's own `tangential mindlin`
and `mindlin_rescale/force` on the same input and prints the Markdown table of docs/lammps.md.
scene3d: lammps/examples/impact_3d.in (dimension 3, the two-component memory) in the xz plane
against the same scene to 1e-6; then, with 100 steps per contact and capacity 64 (no merges: the
memory is exact), the xz plane and a plane of impact turned in 3D (a = (1, 2, 2)/3,
d = (2, 1, -2)/3) each against the scene with exact memory, and against each other (objectivity),
to 1e-6; and prints, without a tolerance, how far the turned plane moves psi_out at capacity 16
(where round-off decides which bands merge).
winkler: impact.in and impact_3d.in with `-var law winkler` (kz, kx of impact_law.in, kappa = kz/kx)
against `elfric impact --law winkler --param profile=paraboloid,R=...,kz=...,kx=...` with exact
memory (2D; 3D in the xz plane and turned), to 1e-6, and at capacity 16 (2D) to 1e-4
(WINKLER_MERGE_TOLERANCE: why not 1e-6).
exact: impact.in with `capacity exact` against the scene with exact memory (`--capacity 0`), to
1e-6; at capacity 4 the same input must differ from that scene by more than 1e-6 (its memory
merges); and the contacts at step 1500 (compute pair/local): with exact memory every error bound
0 and some contact holding more than 4 bands, at capacity 4 some error bound > 0.
exact3d: impact_3d.in with `capacity exact` (2000 steps per contact, where capacity 64 would fill)
in the xz plane and turned in 3D, each against the scene with exact memory and against each
other, to 1e-6.
merge: impact.in with `merge force_relative` at capacities 4 and 16 against the scene with
`--merge-rule force_relative` at the same capacity, to 2e-3 (MERGE_TOLERANCE: why not 1e-6), and
at capacity 4 the two rules must differ by more than ten times that (the keyword reaches the engine).
mpi: the pairs drift across the ranks' boundary in mid-contact (drift 2); with newton_pair on and
off, 2 ranks must give the
1-rank result to round-off (1e-12 in psi_out), and 2 ranks without the exchange of the memory
between ranks (exchange no) must not (the negative control: > 1e-6).
restart: the run stopped at step 1500 with write_restart and continued by INPUT's *_resume.in must
give the uninterrupted run's result to round-off (1e-12).
restart_stamp: a restart file whose pair_style elfric stamp is damaged (another format number; no
stamp, as before the stamp existed) must be refused by read_restart with an ERROR naming it.
NAME=VALUE: further -var NAME VALUE for every run (impact_3d.in's plane of impact).
"""
import csv
import io
import os
import subprocess
import sys
import tempfile

E, NU, F, R, M = 2.1e11, 0.3, 0.3, 0.01, 0.0329  # as lammps/examples/impact.in
VN = float(os.environ.get("VN", "1e-5"))
KAPPA = (2 - NU) / (2 * (1 - NU))
TOLERANCE = 1e-6


# impact_law.in's winkler: an elastic foundation on the pair's paraboloid gap, kappa = kz/kx.
KZ, KX = 1e15, 8e14
HERTZ = ["--law", "hertz", "--param", f"R={R / 2!r}", "--body", f"E={E!r},nu={NU!r}"]
WINKLER = ["--law", "winkler", "--param", f"profile=paraboloid,R={R / 2!r},kz={KZ!r},kx={KX!r}"]


def elfric_scene(elfric, psi, trace=False, capacity=16, steps=2000, merge=None, law=HERTZ):
    """elfric's own scene: its rows for the incidences psi (or the trace of the first)."""
    args = [elfric, "impact", *law, "--mass", repr(M), "--bodies", "equal", "--friction", repr(F), "--vn", repr(VN),
            "--capacity", str(capacity), "--steps", str(steps), "--psi", ",".join(map(repr, psi))]
    if merge:
        args += ["--merge-rule", merge]
    if trace:
        args.append("--trace")
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


def scene_psi_out(elfric, psi_in, **options):
    return {psi: float(r["psi_out"]) for psi, r in zip(psi_in, elfric_scene(elfric, psi_in, **options))}


def lammps_psi_out(lammps, script, dt, model, workdir, launcher=(), extra=(), kappa=KAPPA):
    """{psi_in: psi_out} of every pair in one run of the input (run in its folder: it includes its neighbours)."""
    out = os.path.join(workdir, "impact.out")
    subprocess.run([*launcher, lammps, "-in", script, "-log", "none", "-screen", "none", "-var", "dt", repr(dt),
                    "-var", "model", model, "-var", "vn", repr(VN), "-var", "out", out, *extra],
                   check=True, cwd=os.path.dirname(script))
    return read_psi_out(out, kappa)


def read_psi_out(out, kappa=KAPPA):
    """{psi_in: psi_out}: the contact point's velocity after the impact over f kappa v_n."""
    result = {}
    three_d = False
    for line in open(out):
        if line.startswith("#"):
            three_d = "(v1-v2).d" in line  # impact_3d_report.in
            continue
        psi, dv, spin_i, spin_j, _ = map(float, line.split())
        if three_d:  # along d: the centres, plus the spin of both rims about g = a x d
            slide = dv + R * (spin_i + spin_j)
        else:  # along t = -y: the centres, minus the spin of both rims about z
            slide = -dv - R * (spin_i + spin_j)
        result[psi] = slide / (F * kappa * VN)
    return result


def largest_difference(a, b):
    return max(abs(a[psi] - b[psi]) for psi in a)


# The time step of the scene at VN (elfric impact's first trace row), written down so that the
# mpi and restart checks need no elfric CLI.
DT = 3.0088641583194275e-07


# impact_3d.in's plane of impact turned in 3D: a proper rotation of (a, d) = (x, -z).
TURNED = ["-var", "ax", repr(1 / 3), "-var", "ay", repr(2 / 3), "-var", "az", repr(2 / 3),
          "-var", "dx", repr(2 / 3), "-var", "dy", repr(1 / 3), "-var", "dz", repr(-2 / 3)]


def check_scene_3d(elfric, lammps, script):
    ok = True
    with tempfile.TemporaryDirectory() as workdir:
        xz = lammps_psi_out(lammps, script, DT, "elfric", workdir)
        psi_in = sorted(xz)
        d = largest_difference(xz, scene_psi_out(elfric, psi_in))
        print(f"3D, xz plane, capacity 16: largest |psi_out - psi_out(elfric impact)| = {d:.3e} (<= {TOLERANCE:g})")
        ok = ok and d <= TOLERANCE
        # 100 steps per contact: the memory stays within 64 bands (elfric impact --steps 100 gives the
        # same psi_out at --capacity 64 as with exact memory, --capacity 0), so nothing merges.
        dt = float(elfric_scene(elfric, [1.0], trace=True, steps=100)[0]["t"])
        exact = scene_psi_out(elfric, psi_in, capacity=0, steps=100)
        coarse = ["-var", "capacity", "64"]
        plain = lammps_psi_out(lammps, script, dt, "elfric", workdir, extra=coarse)
        turned = lammps_psi_out(lammps, script, dt, "elfric", workdir, extra=coarse + TURNED)
        for name, got in (("xz plane", plain), ("turned plane", turned)):
            d = largest_difference(got, exact)
            print(f"3D, {name}, 100 steps, capacity 64 (exact): largest |psi_out - psi_out(exact scene)| = {d:.3e} "
                  f"(<= {TOLERANCE:g})")
            ok = ok and d <= TOLERANCE
        d = largest_difference(plain, turned)
        print(f"objectivity, 100 steps, capacity 64: largest |psi_out(turned) - psi_out(xz)| = {d:.3e} (<= {TOLERANCE:g})")
        ok = ok and d <= TOLERANCE
        d = largest_difference(xz, lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=TURNED))
        print(f"for information, 2000 steps, capacity 16: largest |psi_out(turned) - psi_out(xz)| = {d:.3e} "
              "(round-off deciding which bands merge; no tolerance)")
    return 0 if ok else 1


def contacts_at(lammps, script, capacity, workdir, step=1500):
    """(bands, error bound) of every contact listed at `step` by impact.in's compute pair/local."""
    out = os.path.join(workdir, "impact.out")
    lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=["-var", "capacity", capacity, "-var", "contacts", "yes"])
    lines = open(out + ".contacts").read().split("\n")
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP") and int(lines[k + 1]) == step)
    count = int(lines[start + 3])
    rows = [line.split() for line in lines[start + 9:start + 9 + count]]
    return [(float(r[1]), float(r[2])) for r in rows]


def check_exact(elfric, lammps, script):
    ok = True
    with tempfile.TemporaryDirectory() as workdir:
        exact = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=["-var", "capacity", "exact"])
        psi_in = sorted(exact)
        scene = scene_psi_out(elfric, psi_in, capacity=0)
        d = largest_difference(exact, scene)
        print(f"capacity exact: largest |psi_out - psi_out(elfric impact --capacity 0)| = {d:.3e} (<= {TOLERANCE:g})")
        ok = ok and d <= TOLERANCE
        four = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=["-var", "capacity", "4"])
        d = largest_difference(four, scene)
        print(f"capacity 4: largest |psi_out - psi_out(exact scene)| = {d:.3e} (must exceed {TOLERANCE:g}: it merges)")
        ok = ok and d > TOLERANCE
        for capacity in ("exact", "4"):
            rows = contacts_at(lammps, script, capacity, workdir)
            bands, bound = max(b for b, _ in rows), max(e for _, e in rows)
            print(f"capacity {capacity}, step 1500: {len(rows)} pairs listed, most bands {bands:g}, "
                  f"largest error bound {bound:.3e}")
            ok = ok and (bound == 0 and bands > 4 if capacity == "exact" else bound > 0)
    return 0 if ok else 1


def check_exact_3d(elfric, lammps, script):
    ok = True
    with tempfile.TemporaryDirectory() as workdir:
        exact = ["-var", "capacity", "exact"]
        plain = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=exact)
        turned = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=exact + TURNED)
        scene = scene_psi_out(elfric, sorted(plain), capacity=0)
        for name, got in (("xz plane", plain), ("turned plane", turned), ("turned vs xz plane", turned)):
            d = largest_difference(got, plain if name == "turned vs xz plane" else scene)
            print(f"3D, capacity exact, {name}: largest |psi_out difference| = {d:.3e} (<= {TOLERANCE:g})")
            ok = ok and d <= TOLERANCE
    return 0 if ok else 1


# LAMMPS's overlap r_i + r_j - |x_i - x_j| carries round-off of about 1e-9 of the tiny approach,
# and where a merge has near-tied candidates (sticking impacts: the loading bands' weights are
# nearly equal) that round-off decides which pair merges. The width-weighted merges of
# force_relative move F_x when they happen, so a different choice moves psi_out: measured 8.2e-5
# (capacity 4) and 6.8e-4 (16) against the scene, and LAMMPS's own psi_out moves by up to 9e-4
# when only v_n (and with it the round-off) changes, where the scene's does not (Hertz is
# self-similar). Exact memory has no choice to make and agrees to 2e-7 at every v_n.
MERGE_TOLERANCE = 2e-3


def check_merge(elfric, lammps, script):
    ok = True
    with tempfile.TemporaryDirectory() as workdir:
        for capacity in ("4", "16"):
            relative = lammps_psi_out(lammps, script, DT, "elfric", workdir,
                                      extra=["-var", "capacity", capacity, "-var", "merge", "force_relative"])
            scene = scene_psi_out(elfric, sorted(relative), capacity=int(capacity), merge="force_relative")
            d = largest_difference(relative, scene)
            print(f"capacity {capacity}, merge force_relative: largest |psi_out - psi_out(elfric impact "
                  f"--merge-rule force_relative)| = {d:.3e} (<= {MERGE_TOLERANCE:g})")
            ok = ok and d <= MERGE_TOLERANCE
            if capacity == "4":  # where the rules differ most (at 16 by 2.5e-3, too close to the tolerance)
                least = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=["-var", "capacity", capacity])
                d = largest_difference(relative, least)
                print(f"capacity 4: largest |psi_out(force_relative) - psi_out(least_bound)| = {d:.3e} "
                      f"(must exceed 10 x {MERGE_TOLERANCE:g}: the keyword reaches the engine)")
                ok = ok and d > 10 * MERGE_TOLERANCE
    return 0 if ok else 1


# With 16 bands LAMMPS's round-off in zeta decides near-tied merges at small psi (as for Hertz at
# other v_n, docs/lammps.md): measured 4.0e-5 against the scene at capacity 16, 1.1e-6 at 64, 2.9e-7
# with exact memory, which has no merge to choose.
WINKLER_MERGE_TOLERANCE = 1e-4


def check_winkler(elfric, lammps, script, script_3d):
    """impact.in and impact_3d.in with -var law winkler against the scene with --law winkler."""
    ok = True
    law, kappa = ["-var", "law", "winkler"], KZ / KX
    dt = float(elfric_scene(elfric, [1.0], trace=True, law=WINKLER)[0]["t"])
    with tempfile.TemporaryDirectory() as workdir:
        runs = [("2D", script, "exact", [], TOLERANCE), ("2D", script, "16", [], WINKLER_MERGE_TOLERANCE),
                ("3D, xz plane", script_3d, "exact", [], TOLERANCE),
                ("3D, turned plane", script_3d, "exact", TURNED, TOLERANCE)]
        scenes = {}
        for name, path, capacity, plane, tolerance in runs:
            got = lammps_psi_out(lammps, path, dt, "elfric", workdir, extra=law + ["-var", "capacity", capacity] + plane,
                                 kappa=kappa)
            if capacity not in scenes:
                scenes[capacity] = scene_psi_out(elfric, sorted(got), capacity=0 if capacity == "exact" else int(capacity),
                                                 law=WINKLER)
            d = largest_difference(got, scenes[capacity])
            print(f"winkler, {name}, capacity {capacity}: largest |psi_out - psi_out(elfric impact --law winkler)| = "
                  f"{d:.3e} (<= {tolerance:g})")
            ok = ok and d <= tolerance
    return 0 if ok else 1


def check_mpi(lammps, script, mpirun, extra=()):
    launch = [mpirun, "-np", "2", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    ok = True
    for newton in ("on", "off"):
        drift = ["-var", "drift", "2", "-var", "newton", newton, *extra]
        with tempfile.TemporaryDirectory() as workdir:
            one = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=drift)
            two = lammps_psi_out(lammps, script, DT, "elfric", workdir, launch, drift)
            lost = lammps_psi_out(lammps, script, DT, "elfric", workdir, launch, drift + ["-var", "exchange", "no"])
        same, control = largest_difference(one, two), largest_difference(one, lost)
        print(f"newton {newton}: 2 ranks vs 1 rank, pairs crossing ranks mid-contact: "
              f"largest |psi_out difference| = {same:.3e} (<= 1e-12)")
        print(f"newton {newton}: negative control, memory not exchanged: {control:.3e} (must exceed 1e-6)")
        ok = ok and same <= 1e-12 and control > 1e-6
    return 0 if ok else 1


def check_restart(lammps, script, extra=()):
    resume = os.path.splitext(script)[0] + "_resume.in"
    with tempfile.TemporaryDirectory() as workdir:
        whole = lammps_psi_out(lammps, script, DT, "elfric", workdir, extra=extra)
        out = os.path.join(workdir, "impact.out")
        subprocess.run([lammps, "-in", script, "-log", "none", "-screen", "none", "-var", "dt", repr(DT),
                        "-var", "vn", repr(VN), "-var", "stop", "1500", "-var", "out", out, *extra],
                       check=True, cwd=os.path.dirname(script))
        subprocess.run([lammps, "-in", resume, "-log", "none", "-screen", "none", "-var", "out", out, *extra],
                       check=True, cwd=os.path.dirname(script))
        resumed = read_psi_out(out)
    d = largest_difference(whole, resumed)
    print(f"write_restart at step 1500 + read_restart vs one run: largest |psi_out difference| = {d:.3e} (<= 1e-12)")
    return 0 if d <= 1e-12 else 1


def check_restart_stamp(lammps, script):
    resume = os.path.splitext(script)[0] + "_resume.in"
    ok = True
    with tempfile.TemporaryDirectory() as workdir:
        out = os.path.join(workdir, "impact.out")
        subprocess.run([lammps, "-in", script, "-log", "none", "-screen", "none", "-var", "dt", repr(DT),
                        "-var", "vn", repr(VN), "-var", "stop", "1500", "-var", "out", out],
                       check=True, cwd=os.path.dirname(script))
        data = open(out + ".restart", "rb").read()
        at = data.find(b"EFRL")  # the stamp's magic, little-endian 0x4c524645
        damaged = {"format 99": data[:at + 4] + (99).to_bytes(4, "little") + data[at + 8:],
                   "predates its versioned format": data[:at] + b"XXXX" + data[at + 4:]}
        for expected, content in damaged.items():
            open(out + ".restart", "wb").write(content)
            run = subprocess.run([lammps, "-in", resume, "-log", "none", "-var", "out", out],
                                 capture_output=True, text=True, cwd=os.path.dirname(script))
            refused = run.returncode != 0 and "ERROR" in run.stdout and expected in run.stdout
            print(f"restart file with a damaged stamp ({expected}): {'refused' if refused else 'NOT refused'}")
            ok = ok and at >= 0 and refused
    return 0 if ok else 1


def variables(pairs):
    """NAME=VALUE ... as -var NAME VALUE ..."""
    return [word for pair in pairs for word in ("-var", *pair.split("=", 1))]


def main():
    mode = sys.argv[1]
    if mode == "mpi":
        return check_mpi(os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]), sys.argv[4], variables(sys.argv[5:]))
    if mode == "restart_stamp":
        return check_restart_stamp(os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]))
    if mode == "restart":
        return check_restart(os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]), variables(sys.argv[4:]))
    if mode == "exact":
        return check_exact(*(os.path.abspath(p) for p in sys.argv[2:5]))
    if mode == "exact3d":
        return check_exact_3d(*(os.path.abspath(p) for p in sys.argv[2:5]))
    if mode == "merge":
        return check_merge(*(os.path.abspath(p) for p in sys.argv[2:5]))
    if mode == "winkler":
        return check_winkler(*(os.path.abspath(p) for p in sys.argv[2:6]))
    if mode == "scene3d":
        return check_scene_3d(*(os.path.abspath(p) for p in sys.argv[2:5]))
    elfric, lammps, script = (os.path.abspath(p) for p in sys.argv[2:5])
    table = "--table" in sys.argv
    dt = float(elfric_scene(elfric, [1.0], trace=True)[0]["t"])
    if abs(dt - DT) > 1e-15 * DT and VN == 1e-5:
        print(f"the scene's time step {dt!r} is not DT = {DT!r}: update DT")
        return 1
    models = ["elfric"] + (["mindlin", "mindlin_rescale/force"] if table else [])
    with tempfile.TemporaryDirectory() as workdir:
        runs = [lammps_psi_out(lammps, script, dt, m, workdir) for m in models]
    psi_in = sorted(runs[0])
    scene = [float(r["psi_out"]) for r in elfric_scene(elfric, psi_in)]
    worst = 0.0
    rows = []
    for k, psi in enumerate(psi_in):
        got = runs[0][psi]
        worst = max(worst, abs(got - scene[k]))
        rows.append([psi, scene[k], got, abs(got - scene[k])] + [run[psi] for run in runs[1:]])
    if table:
        print("| psi_in | elfric scene | elfric-lammps | difference | LAMMPS mindlin | LAMMPS mindlin_rescale/force |")
        print("| ---: | ---: | ---: | ---: | ---: | ---: |")
        for psi, s, g, d, *others in rows:
            print(f"| {psi:g} | {s:.6f} | {g:.6f} | {d:.1e} | " + " | ".join(f"{o:.4f}" for o in others) + " |")
    print(f"largest |psi_out(elfric-lammps) - psi_out(elfric impact)| = {worst:.3e} (tolerance {TOLERANCE:g})")
    return 0 if worst <= TOLERANCE else 1


if __name__ == "__main__":
    sys.exit(main())
