#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# elfric plan on the default scene's spheres (two steel spheres R = 10 mm, f = 0.3, zeta = 5 um):
# a normal load alone needs no tangential model, a monotone loading the Cattaneo-Mindlin closed
# form, the fretting cycle (Q* = 0.6 f Fz) Masing with one turning point (Mindlin-Deresiewicz is
# exact there), the oblique impacts the engine (a fixed capacity with the force_relative merge rule);
# asking for dissipation rules out the closed forms.
set -euo pipefail
elfric=$(realpath "$1")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
law=(--law hertz --param R=0.005 --body E=2.1e11,nu=0.3 --friction 0.3)
# xi* = f kappa zeta (1 - 0.4^(2/3)) gives Q*/(f Fz) = 0.6 for Hertz; kappa = (2 - nu)/(2 (1 - nu))
awk 'BEGIN { z = 5e-6; k = 1.7 / 1.4; s = 0.3 * k * z * (1 - 0.4 ^ (2 / 3)); print "zeta,xi"
  print z ",0"; for (i = 1; i <= 8; i++) print z "," s * i / 8
  for (i = 1; i <= 16; i++) print z "," s * (1 - i / 8)
  for (i = 1; i <= 16; i++) print z "," s * (-1 + i / 8) }' > "$tmp/fretting.csv"
awk 'BEGIN { print "zeta,xi"; for (i = 1; i <= 20; i++) print 5e-6 * i / 20 ",0" }' > "$tmp/normal.csv"
awk 'BEGIN { print "zeta,xi"; print "5e-6,0"; for (i = 1; i <= 20; i++) print 5e-6 "," 1.5e-6 * i / 20 }' > "$tmp/loading.csv"
chosen() { awk -F, '$6 == "yes" { print $1 }'; }
check() {  # file-or-args, expected model
  local want=$1; shift
  local out; out=$("$elfric" plan "${law[@]}" "$@")
  echo "$out"
  local got; got=$(echo "$out" | chosen)
  [[ "$got" == "$want" ]] || { echo "plan $*: chose '$got', expected '$want'"; exit 1; }
}
check none --path "$tmp/normal.csv" --tolerance 1e-9
check cattaneo-mindlin --path "$tmp/loading.csv" --tolerance 1e-9
check masing-1 --path "$tmp/fretting.csv" --tolerance 1e-9
out=$("$elfric" plan "${law[@]}" --path "$tmp/fretting.csv" --tolerance 1e-9)
# Masing's error on the fretting cycle is rounding; the monotone closed form misses the unloading (0.045 f Fz at xi = 0 after Q* = 0.6 f Fz: 0.6 - 2 (1 - (1 - 0.2286)^1.5))
echo "$out" | awk -F, '$1 == "masing-1" && $2 > 1e-12 { print "masing-1 error " $2; exit 1 }
  $1 == "cattaneo-mindlin" && $2 < 0.04 { print "cattaneo-mindlin error " $2 " on unloading"; exit 1 }'
imp=(--impacts 0.5,2,6 --mass 0.0329 --vn 0.1 --bodies equal --steps 400)
out=$("$elfric" plan "${law[@]}" "${imp[@]}" --tolerance 1e-3)
echo "$out"
echo "$out" | chosen | grep -Eq '^(capacity-|merge-|exact)' || { echo "impacts: not an engine model"; exit 1; }
# The default scene's impacts (docs/plan.md): each fixed capacity tried with both merge rules, named
# in the merge_rule column; the chosen model's measured error within the tolerance. force_relative
# meets 1e-3 of the current f Fz at capacity 32 (5.4e-4), where least_bound (1.2e-3) would need 64.
out=$("$elfric" plan "${law[@]}" --impacts 0.25,0.5,1,2,4,6,8 --mass 0.0329 --vn 0.1 --bodies equal --tolerance 1e-3)
echo "$out"
echo "$out" | awk -F, -v tol=1e-3 '/^#/ { next } !header { for (i = 1; i <= NF; i++) col[$i] = i; header = 1; next }
  { rule[$col["merge_rule"]] = 1 }
  $col["chosen"] == "yes" { chosen = $1; error = $col["max_error"] }
  END { if (!rule["least_bound"] || !rule["force_relative"]) { print "impacts: the report lacks a merge rule"; exit 1 }
        if (chosen == "" || error + 0 > tol) { print "impacts: chose " chosen " with error " error; exit 1 }
        if (chosen != "capacity-32-force-relative") { print "impacts: chose " chosen; exit 1 } }'
out=$("$elfric" plan "${law[@]}" --path "$tmp/normal.csv" --tolerance 1e-9 --outputs fx,dissipation)
echo "$out" | grep -q "dissipation tracking needed"
[[ "$(echo "$out" | chosen)" != none ]] || { echo "dissipation asked: chose none"; exit 1; }
# bad input: one line on stderr, exit 2, nothing on stdout
for bad in "--path $tmp/normal.csv --tolerance 0" "--path $tmp/normal.csv --impacts 1 --tolerance 1e-3" \
           "--path $tmp/normal.csv --tolerance 1e-3 --outputs energy" "--impacts 1 --tolerance 1e-3"; do
  set +e; o=$("$elfric" plan "${law[@]}" $bad 2> "$tmp/err"); rc=$?; set -e
  [[ $rc == 2 && -z "$o" && $(wc -l < "$tmp/err") == 1 ]] || { echo "plan $bad: rc $rc"; cat "$tmp/err"; exit 1; }
done
echo "plan: ok"
