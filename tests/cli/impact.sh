#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# elfric impact: sliding throughout from psi_in = 4 chi - 1 (psi_out = psi_in - 4 chi to the
# rebound speed's O(dt^2)), rigid limits of the CSV, --trace from first touch to separation,
# --merge-rule, and the default scene's impact section.
set -euo pipefail
elfric=$(realpath "$1")
args=(impact --law hertz --param R=0.01 --body E=2.1e11,nu=0.3 --mass 0.0329 --friction 0.3 --vn 0.1)
out=$("$elfric" "${args[@]}" --psi 5,6,10)
echo "$out"
echo "$out" | awk -F, 'NR == 1 { if ($1 != "psi_in" || $2 != "psi_out" || $6 != "chi") { print "bad header"; exit 1 } next }
  { d = $2 - ($1 - 4 * $6); if (d < 0) d = -d; if (d > 1e-8) { print "psi_in " $1 ": psi_out - (psi_in - 4 chi) = " d; exit 1 }
    r = $10; if (r < 0) r = -r; if (r > 1e-6 * $9) { print "energy residual " $10 " against dissipation " $9; exit 1 } }'
# psi_in < 1: the contact starts stuck (dxi/dzeta < f kappa); psi_in > 1: it starts sliding.
for case in "0.5 stuck" "2 gross-slip"; do
  set -- $case
  trace=$("$elfric" "${args[@]}" --psi "$1" --trace --steps 200)
  echo "$trace" | awk -F, -v first="$2" 'NR == 1 { if ($0 != "t,zeta,xi,Fz,Fx,regime") bad = "bad trace header"; next }
    NR == 2 && $6 != first { bad = "first step " $6 ", not " first }
    { last = $2; n++ }
    END { if (!bad && last > 0) bad = "trace ends in contact"; if (!bad && (n < 190 || n > 210)) bad = n " steps"
          if (bad) { print bad; exit 1 } }'
done
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# --merge-rule with --capacity (docs/history.md, "merging"): both rules keep psi_out near the exact
# engine's at capacity 16 (force_relative moves it by up to 2.4e-3 on the benchmark's impact), and
# they differ; without --capacity, or an unknown rule: exit 2, one line naming it, no stdout.
psi_out() { "$elfric" "${args[@]}" --psi 0.5,2 --steps 400 "$@" | awk -F, 'NR > 1 { print $2 }'; }
exact=$(psi_out)
least=$(psi_out --capacity 16 --merge-rule least_bound)
relative=$(psi_out --capacity 16 --merge-rule force_relative)
[[ "$least" != "$relative" ]] || { echo "--merge-rule: the two rules give the same psi_out"; exit 1; }
paste <(echo "$exact") <(echo "$relative") | awk '{ d = $1 - $2; if (d < 0) d = -d
  if (d > 5e-3) { print "force_relative: psi_out " $2 " against exact " $1; exit 1 } }'
for bad in "--merge-rule force_relative:needs --capacity" "--capacity 16 --merge-rule fast:--merge-rule = 'fast'"; do
  set +e; o=$("$elfric" "${args[@]}" --psi 1 ${bad%%:*} 2> "$tmp/err"); rc=$?; set -e
  [[ $rc == 2 && -z "$o" && $(wc -l < "$tmp/err") == 1 ]] && grep -qF -- "${bad#*:}" "$tmp/err" ||
    { echo "impact ${bad%%:*}: rc $rc"; cat "$tmp/err"; exit 1; }
done
# --plot draws rigid Coulomb as a function over the plotted range, with its kink at psi_in = 4 chi,
# not only at the given incidences (issue 12, item 11): two incidences, a curve of hundreds of points.
if command -v gnuplot >/dev/null; then
  chi=$("$elfric" "${args[@]}" --psi 1,6 --plot "$tmp/impact.svg" | awk -F, 'NR == 2 { print $6 }')
  python3 - "$tmp/impact.svg" "$chi" <<'PY'
import re, sys
svg, chi = open(sys.argv[1]).read(), float(sys.argv[2])
after = svg[svg.index("<title>rigid Coulomb</title>"):]
d = re.search(r"<path[^>]* d='([^']*)'", after).group(1)        # the curve's own path: legend sample, then curve
subpaths = [re.findall(r"([-\d.]+),([-\d.]+)", sub) for sub in d.split("M")]
pts = [(float(x), float(y)) for x, y in max(subpaths, key=len)]
assert len(pts) >= 400, f"rigid Coulomb drawn through {len(pts)} points"
x0, x1 = pts[0][0], pts[-1][0]
flat = [p for p in pts if abs(p[1] - pts[0][1]) < 0.02]   # psi_out = 0 below the kink
kink = 0 + 6 * (flat[-1][0] - x0) / (x1 - x0)            # the plotted range is [0, 6]
# the kink is a sample of its own; reading it back costs the SVG's 0.01 px rounding and the 0.02 px
# flatness test above, about 1e-4 in psi_in on this plot (measured: 1e-4): 2e-3 leaves a margin
assert abs(kink - 4 * chi) < 2e-3, f"kink at psi_in = {kink}, 4 chi = {4 * chi}"
print(f"rigid Coulomb: {len(pts)} points, kink at psi_in = {kink:.4f} (4 chi = {4 * chi:.4f})")
PY
fi
scene=$(cd "$tmp" && "$elfric" 2> "$tmp/scene.err")
echo "$scene" | grep -q "^# oblique impact of the two spheres"
grep -q "impact.svg" "$tmp/scene.err"  # the message about files written: stderr (stdout: data only)
echo "impact: ok"
