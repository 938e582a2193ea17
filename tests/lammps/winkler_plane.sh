#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# pair_coeff ... winkler kz kx ... plane T: a disc of radius r pressed by zeta into a frozen plane
# atom takes the pair's foundation on the gap x^2/(2r), R* = r (not the r/2 of two equal discs):
# F_z = pi kz r zeta^2 (Johnson 1985, elastic foundation; laws/winkler.hpp), to 1e-9 relative
# (zeta = r_i + r_j - |x_i - x_j| carries round-off of about 1e-11 of itself here: measured 9e-12). Negative
# control: the same disc against a disc of its own size must give the r/2 force, half of it.
set -uo pipefail
lmp=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
kz=1e15 r=0.01 zeta=1e-5
scene() {  # scene PLANE_DIAMETER PAIR_COEFF_KEYWORDS: the force on the disc after setup
  cat > "$work/in" <<IN
dimension 2
units si
atom_style sphere
atom_modify map array
boundary f f p
comm_modify vel yes
region box block -1 1 -1 1 -0.01 0.01
create_box 2 box
create_atoms 1 single $(awk -v r=$r -v z=$zeta 'BEGIN {printf "%.17g", -r + z}') 0 0 units box
create_atoms 2 single $(awk -v d=$1 'BEGIN {printf "%.17g", d / 2}') 0 0 units box
set type 1 diameter $(awk -v r=$r 'BEGIN {printf "%.17g", 2 * r}')
set type 2 diameter $1
group planes type 2
fix hold planes freeze
pair_style elfric
pair_coeff * * winkler $kz 8e14 friction 0.3
pair_coeff 1 2 winkler $kz 8e14 friction 0.3 $2
neighbor 0.001 nsq
thermo 0
run 0
print "FORCE \$(fx[1]:%.17g)"
IN
  "$lmp" -in "$work/in" -log none 2>&1 | tee "$work/out" | awk '/^FORCE/ {print $2}'
}
check() {  # check WHAT GOT EXPECTED
  if ! awk -v g="$2" -v e="$3" 'BEGIN {d = (g - e) / e; exit !(g != "" && d < 1e-9 && d > -1e-9)}'; then
    echo "FAIL: $1: F_x on the disc = '$2', expected $3"; cat "$work/out"; exit 1
    cat "$work/out"
  fi
  echo "ok: $1: $2 (expected $3)"
}
plane=$(awk -v k=$kz -v r=$r -v z=$zeta 'BEGIN {printf "%.17g", -3.141592653589793 * k * r * z * z}')
check "disc against a plane atom, R* = r" "$(scene 1 "plane 2")" "$plane"
equal=$(awk -v k=$kz -v r=$r -v z=$zeta 'BEGIN {printf "%.17g", -3.141592653589793 * k * (r / 2) * z * z}')
check "negative control: two equal discs, R = r/2" "$(scene $(awk -v r=$r 'BEGIN {print 2 * r}') "")" "$equal"
