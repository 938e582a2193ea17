#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# elfric-lammps refuses what it cannot do, each with a message that says why: 3D input without
# atom IDs (the memory is kept from the atom of the lower ID), a missing 'comm_modify vel yes', a
# bad capacity, an unknown merge rule or force_relative where nothing merges by a rule (3D, exact), a restitution outside (0.01, 1], an unknown tension mode, a plane type not in the
# pair, a plane whose atoms are not frozen; an unknown normal law, registry laws pair_style elfric
# refuses (power, cone, cylinder), and for law winkler damping (restitution < 1, tension clip), kappa
# (it is kz/kx) and a bad kz. 3D input itself runs (two overlapping spheres), and so does input
# with capacity exact, and with law winkler (capacity 16 and exact), in 2D and 3D.
set -uo pipefail
lmp=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
expect() {  # expect "what" "message" <input lines>
  local what=$1 message=$2
  cat > "$work/in"
  "$lmp" -in "$work/in" -log none > "$work/out" 2>&1
  local rc=$?
  if ((rc == 0)) || ! grep -q "ERROR: .*$message" "$work/out"; then
    echo "FAIL: $what: exit $rc, no 'ERROR: ...$message' in:"; cat "$work/out"; exit 1
  fi
  echo "ok: $what"
}
scene() {  # scene DIMENSION COMM PAIR_STYLE_ARGS [PAIR_COEFF_KEYWORDS]
  cat <<IN
dimension $1
units si
atom_style sphere
boundary f f p
$2
region box block -0.1 0.1 -0.1 0.1 -0.1 0.1
create_box 1 box
create_atoms 1 single -0.00999 0 0 units box
create_atoms 1 single 0.00999 0 0 units box
set type 1 diameter 0.02
pair_style elfric $3
pair_coeff * * ${coeff:-hertz 2.1e11 0.3} friction 0.3 ${4:-}
fix move all nve/sphere
run 1
IN
}
scene 3 "comm_modify vel yes" "" > "$work/in3"
if ! "$lmp" -in "$work/in3" -log none > "$work/out" 2>&1 || grep -q ERROR "$work/out"; then
  echo "FAIL: 3D input must run:"; cat "$work/out"; exit 1
fi
echo "ok: 3D input runs"
for dim in 2 3; do
  scene $dim "comm_modify vel yes" "capacity exact" > "$work/in_exact"
  if ! "$lmp" -in "$work/in_exact" -log none > "$work/out" 2>&1 || grep -q ERROR "$work/out"; then
    echo "FAIL: ${dim}D input with capacity exact must run:"; cat "$work/out"; exit 1
  fi
  echo "ok: ${dim}D input with capacity exact runs"
  for capacity in 16 exact; do
    coeff="winkler 1e15 8e14" scene $dim "comm_modify vel yes" "capacity $capacity" "restitution 1" > "$work/in_winkler"
    if ! "$lmp" -in "$work/in_winkler" -log none > "$work/out" 2>&1 || grep -q ERROR "$work/out"; then
      echo "FAIL: ${dim}D input with law winkler, capacity $capacity must run:"; cat "$work/out"; exit 1
    fi
    echo "ok: ${dim}D input with law winkler, capacity $capacity runs"
  done
done
coeff="hertzz 2.1e11 0.3" scene 2 "comm_modify vel yes" "" | expect "law hertzz" "law = 'hertzz' is not a normal law of pair_style elfric (hertz or winkler)"
coeff="power 50 3" scene 2 "comm_modify vel yes" "" | expect "law power" "law power is refused: its profile c"
coeff="cone 0.1 0" scene 2 "comm_modify vel yes" "" | expect "law cone" "law cone is refused: a cone"
coeff="cylinder 0.01 0" scene 2 "comm_modify vel yes" "" | expect "law cylinder" "law cylinder is refused: it is a plane-strain line contact"
coeff="winkler 1e15 8e14" scene 2 "comm_modify vel yes" "" "restitution 0.5" | expect "winkler, restitution 0.5" "restitution e = 0.5: Tsuji's damping and its e(alpha) are derived for hertz; law winkler has no damping"
coeff="winkler 1e15 8e14" scene 3 "comm_modify vel yes" "" "tension clip" | expect "winkler, tension clip" "restitution e = 1, tension clip: Tsuji's damping"
coeff="winkler 1e15 8e14" scene 2 "comm_modify vel yes" "" "kappa 1.2" | expect "winkler, kappa" "kappa = 1.2: law winkler takes kappa = kz/kx"
coeff="winkler -1 8e14" scene 2 "comm_modify vel yes" "" | expect "winkler, kz -1" "winkler: kz = -1 must be finite and > 0"
scene 3 "comm_modify vel yes
atom_modify id no" "" | expect "3D without atom IDs" "dimension 3 needs atom IDs .*'atom_modify id no' is not supported"
scene 2 "" "" | expect "no ghost velocities" "add 'comm_modify vel yes'"
scene 2 "comm_modify vel yes" "capacity 5" | expect "capacity 5" "capacity = '5' must be one of 4, 8, 16, 32, 64 or exact"
scene 2 "comm_modify vel yes" "capacity 0" | expect "capacity 0" "capacity = '0' must be one of 4, 8, 16, 32, 64 or exact"
scene 2 "comm_modify vel yes" "capacity inexact" | expect "capacity inexact" "capacity = 'inexact' must be one of 4, 8, 16, 32, 64 or exact"
scene 2 "comm_modify vel yes" "exchange maybe" | expect "exchange maybe" "exchange = 'maybe' must be yes or no"
scene 2 "comm_modify vel yes" "merge fastest" | expect "merge fastest" "merge = 'fastest' must be least_bound or force_relative"
scene 3 "comm_modify vel yes" "merge force_relative" | expect "merge force_relative in 3D" "merge force_relative needs a fixed capacity in dimension 2 (here dimension 3)"
scene 2 "comm_modify vel yes" "capacity exact merge force_relative" | expect "merge force_relative, capacity exact" "merge force_relative needs a fixed capacity in dimension 2 (here dimension 2, capacity exact)"
scene 2 "comm_modify vel yes" "" "restitution 1.5" | expect "restitution 1.5" "restitution e = 1.5, but must be in (0.01, 1]"
scene 2 "comm_modify vel yes" "" "restitution 0" | expect "restitution 0" "restitution e = 0, but must be in (0.01, 1]"
scene 2 "comm_modify vel yes" "" "tension maybe" | expect "tension maybe" "tension = 'maybe' must be allow or clip"
plane() {  # plane PAIR_COEFF_1_2_KEYWORDS FREEZE_LINE: a disc against a plane atom of type 2
  cat <<IN
dimension 2
units si
atom_style sphere
boundary f f p
comm_modify vel yes
region box block -1 1 -1 1 -0.01 0.01
create_box 2 box
create_atoms 1 single -0.01 0 0 units box
create_atoms 2 single 0.5 0 0 units box
set type 1 diameter 0.02
set type 2 diameter 1
pair_style elfric
pair_coeff * * hertz 2.1e11 0.3 friction 0.3
pair_coeff 1 2 hertz 2.1e11 0.3 friction 0.3 $1
group planes type 2
$2
neighbor 0.001 nsq
run 1
IN
}
plane "plane 3" "" | expect "plane 3" "plane = 3 must be one of the two different types I J of this pair_coeff"
plane "plane 2" "" | expect "plane not frozen" "atoms of plane type 2 must not move: put them in the group of a 'fix freeze'"
