#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""lammps.shear_energy: the energy balance of shear.in (lammps/examples/shear_energy.py) against
elfric's own friction work, per cycle, on a small packing (8 x 8 discs, 2 cycles of 2000 steps,
capacity 64 so that no merge costs energy), to TOL; the boundary force from S and the corrected
virial against the contacts' own (to 1e-12 N m); and the negative controls: leaving out any one
term (the tangential stored energy, the normal one, the boundary work, the virial, the torque
correction, the remap jumps, either kinetic energy) must miss by more than TOL.

Usage: shear_energy_check.py ELFRIC_LAMMPS EXAMPLES_DIR [TOL]"""
import argparse
import os
import subprocess
import sys
import tempfile

lmp, examples = sys.argv[1], sys.argv[2]
tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-3
sys.path.insert(0, examples)
import shear_energy  # noqa: E402

with tempfile.TemporaryDirectory() as tmp:
    run = subprocess.run([lmp, "-in", os.path.join(examples, "shear.in"), "-log", "none", "-var", "n", "8",
                          "-var", "cycles", "2", "-var", "capacity", "64", "-var", "energy", "yes",
                          "-var", "energy_dir", tmp, "-var", "energy_every", "10",
                          "-var", "energy_in", os.path.join(examples, "shear_energy.in")],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"elfric-lammps failed:\n{run.stdout[-2000:]}{run.stderr[-2000:]}")
    rows, snaps = shear_energy.load(argparse.Namespace(dir=tmp, model="elfric", E=1e7, nu=0.3))
cycles, identity = shear_energy.balance(rows, snaps, 2e-6, 2000)
for c, _, d, own in cycles:
    print(f"cycle {c}: balance {d:.9g} J, elfric's own work {own:.9g} J, relative difference {(d - own) / own:.2e}")
print(f"boundary force: S and the corrected virial against the contacts' own: {identity:.2e} N m")
if identity > 1e-12:
    sys.exit("the boundary force from the virial disagrees with the contacts' own")
if shear_energy.misses(cycles, tol):
    sys.exit(f"the balance misses elfric's friction work by more than {tol:g}")
for term in ["Et", "En", "W", "virial", "torque", "J", "K", "Krot"]:
    control, _ = shear_energy.balance(rows, snaps, 2e-6, 2000, term)
    worst = max(abs(d - own) / own for _, _, d, own in control)
    print(f"without {term}: misses by up to {worst:.2e}")
    if not shear_energy.misses(control, tol):
        sys.exit(f"negative control: the balance without {term} still agrees to {tol:g}")
