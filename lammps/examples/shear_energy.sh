#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The friction energy per cycle of shear.in (n = 48) for elfric and LAMMPS's mindlin and
# mindlin_rescale/force, from the energy balance measured inside LAMMPS (shear_energy.in, read by
# shear_energy.py): one markdown table per model. Usage: shear_energy.sh ELFRIC_LAMMPS [CYCLES] [DIR]
# (DIR keeps the per-step sums and the contacts every 20 steps, about 0.5 GB per model for 8 cycles).
set -euo pipefail
lmp=$(realpath "$1")
cycles=${2:-8}
dir=$(realpath -m "${3:-shear_energy_out}")
here=$(cd "$(dirname "$0")" && pwd)
for model in elfric mindlin mindlin_rescale/force; do
  out=$dir/${model//\//_}
  rm -rf "$out" && mkdir -p "$out"
  (cd "$here" && "$lmp" -in shear.in -log none -var model "$model" -var cycles "$cycles" -var energy yes \
     -var energy_dir "$out" -var energy_every 20 > "$out/log")
  echo "$model:"
  python3 "$here/shear_energy.py" "$out" "$model" --table
done
