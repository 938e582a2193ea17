#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue 18 (hardening), one case per reproduction: plot names never reach gnuplot as text,
# special files are never replaced, no abort, no hang, no inf/NaN printed with exit 0, and
# every refusal is one line on stderr with exit 2 and nothing on stdout.
set -uo pipefail
elfric=$(realpath "$1")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
H=(--law hertz --param R=0.01 --body E=2.1e11,nu=0.3)
printf 'zeta,xi\n1e-6,0\n1e-6,1e-8\n1e-6,-1e-8\n' >p1.csv
fail=0
report() { if [[ $1 == ok ]]; then echo "ok: $2"; else echo "FAIL: $2"; fail=1; fi; }
# refused <substring> -- <args...>: exit 2, stdout empty, one printable line on stderr naming it
refused() {
  local want=$1; shift 2
  timeout 60 "$elfric" "$@" >out 2>err; local rc=$?
  local lines; lines=$(wc -l <err)
  if [[ $rc -eq 2 && ! -s out && $lines -eq 1 ]] && grep -qF -- "$want" err && ! LC_ALL=C grep -q '[[:cntrl:]]' <(tr -d '\n' <err); then
    report ok "elfric ${*@Q} -> $(cat err)"
  else
    report FAIL "elfric ${*@Q} -> rc=$rc, stdout $(wc -c <out) bytes, stderr $lines lines: $(head -c 300 err) (wanted '$want')"
  fi
}
# finite <args...>: exit 0 within 60 s and no inf or nan anywhere in the output
finite() {
  timeout 60 "$elfric" "$@" >out 2>err; local rc=$?
  if [[ $rc -eq 0 ]] && ! grep -qiE 'inf|nan' out; then report ok "elfric ${*@Q} -> finite"
  else report FAIL "elfric ${*@Q} -> rc=$rc, $(head -c 300 out) $(head -c 300 err)"; fi
}
# answered <args...>: returns within 60 s with exit 0 (finite output) or 2 (one line on stderr)
answered() {
  timeout 60 "$elfric" "$@" >out 2>err; local rc=$?
  if [[ ($rc -eq 0 && ! -s err) || ($rc -eq 2 && ! -s out && $(wc -l <err) -eq 1) ]] && ! grep -qiE 'inf|nan' out; then
    report ok "elfric ${*@Q} -> rc=$rc $(head -c 120 err)"
  else report FAIL "elfric ${*@Q} -> rc=$rc (124: timeout, 134: abort): $(head -c 300 out) $(head -c 300 err)"; fi
}

# 1. a newline in a plot name is refused and no command runs (with gnuplot absent, refused all the same)
refused "control characters" -- normal "${H[@]}" --zeta 1e-6 --plot $'x.svg\n!touch INJ\nz.svg'
[[ ! -e INJ ]] && report ok "no command ran through --plot" || report FAIL "--plot ran a command (INJ exists)"
if command -v gnuplot >/dev/null; then
  "$elfric" normal "${H[@]}" --zeta 1e-6,2e-6 --plot "it's.svg" >out 2>err
  [[ $? -eq 0 && -s "it's.svg" ]] && grep -q '<svg' "it's.svg" && [[ $(ls -A | grep -c '^\.') -eq 0 ]] \
    && report ok "a quote in a plot name: written, no temporary left" || report FAIL "plot to it's.svg: $(cat err)"
fi
# 2. special files and links are not replaced by the atomic rename
mkfifo fifo; ln -s p1.csv link.csv; mkdir folder
table=(table --table normal --law hertz --param R=5 --body E=210000,nu=0.3 --zeta 0.001:0.002:3)
refused "not a regular file" -- "${table[@]}" --output fifo
[[ -p fifo ]] && report ok "the fifo is still a fifo" || report FAIL "the fifo was replaced"
refused "not a regular file" -- "${table[@]}" --output link.csv
[[ -L link.csv ]] && report ok "the link is still a link" || report FAIL "the link was replaced"
refused "not a regular file" -- "${table[@]}" --output folder
# 3. no abort (uncaught Boost exception) on a tiny force
answered normal --law brush --param profile=rounded-punch,b=0.001,R=0.01,kz=1e12,kx=1e12 --force 1e-300
# 4. no hang: huge or denormal approaches, an unreachable table target
answered normal --law rounded-punch-2d --param b=0.001,R=0.002,d=0.01 --body E=2.1e11,nu=0.3 --zeta 1e10
answered normal --law rounded-punch-2d --param b=0.001,R=0.002,d=0.01 --body E=2.1e11,nu=0.3 --zeta 1e17
answered normal --law rounded-punch --param b=0.001,R=0.002 --body E=2.1e11,nu=0.3 --zeta 4.9e-324
refused "not reached" -- table --law hertz --param R=5 --body E=210000,nu=0.3 --friction 0.3 --zeta 0.001:0.002:9 \
  --xi -0.0008:0.0008:17 --target-error 1e-14
# 5. a denormal kappa or friction
refused "--kappa" -- history "${H[@]}" --friction 0.3 --kappa 1e-320 --path p1.csv
refused "--friction" -- history "${H[@]}" --friction 1e-320 --path p1.csv
# 6. a number is a decimal number, all of it
refused "--friction" -- history "${H[@]}" --friction '' --path p1.csv
refused "--friction" -- history "${H[@]}" --friction 0x10 --path p1.csv
refused "--steps" -- impact "${H[@]}" --mass 0.03 --friction 0.3 --vn 0.1 --psi 1 --steps 2e3
refused "--tolerance" -- plan "${H[@]}" --friction 0.3 --tolerance 0x1 --path p1.csv
refused "--friction" -- plan "${H[@]}" --friction '' --tolerance 0.01 --path p1.csv
refused "--steps" -- chung-ooi --test 1 --steps -1
refused "--points" -- chung-ooi --test 1 --points 2.5
refused "--test" -- chung-ooi --test 0
# 7. overflowing outputs are errors naming the input
refused "--zeta = 1e+200" -- normal "${H[@]}" --zeta 1e200
refused "normal velocity = 1e+300" -- impact "${H[@]}" --mass 0.03 --friction 0.3 --vn 1e300 --psi 1
answered normal --law winkler --param profile=paraboloid,R=0.01,kz=1e12,kx=1e12 --force 1e300
# 8. the inverse at tiny forces: F_z(approach(F)) = F
for F in 1e-280 1e-150 1e-120; do
  "$elfric" normal --law rounded-punch --param b=0.001,R=0.002 --body E=2.1e11,nu=0.3 --force $F >out 2>err
  awk -F, -v F=$F 'NR == 2 { r = $2 / F - 1; exit !(r < 1e-9 && r > -1e-9) }' out \
    && report ok "rounded-punch: Fz(approach($F)) = $F" || report FAIL "rounded-punch --force $F: $(tail -1 out) $(cat err)"
done
# a half-width a > b resolves a - b only to ulp(b): a smaller force is refused, never answered wrongly
refused "below the resolution" -- normal --law rounded-punch-2d --param b=0.001,R=0.002 --body E=2.1e11,nu=0.3 --force 1e-20
# 9. the cone's tip: reported as singular, never inf or NaN
printf 'zeta,xi\n1e-6,0\n1e-6,1e-8\n' >cone.csv
finite traction --law cone --param theta=0.1 --body E=2.1e11,nu=0.3 --friction 0.3 --path cone.csv --step 2 --points 3
grep -q '^0,.*,singular$' out && report ok "x = 0 of the cone is marked singular" || report FAIL "cone tip: $(cat out)"
# 13. a tiny gyration ratio: the step follows the tangential mode (energy balanced) or the input is refused
"$elfric" impact "${H[@]}" --mass 0.0329 --friction 0.3 --vn 0.1 --psi 1 --gyration 1e-9 >out 2>err
awk -F, 'NR == 2 { e = 0.5 * 0.0329 * 0.01; exit !($10 < 1e-6 * e && $10 > -1e-6 * e && $2 > -1) }' out \
  && report ok "gyration 1e-9: energy residual $(awk -F, 'NR==2{print $10}' out) J" || report FAIL "gyration 1e-9: $(cat out err)"
refused "gyration ratio or kappa" -- impact "${H[@]}" --mass 0.0329 --friction 0.3 --vn 0.1 --psi 1 --gyration 1e-13
# 15. the scene needs f > 0
refused "friction f = 0" -- scene --friction 0
# 16. unwritable outputs: one line, exit 2, no partial output
refused "/nonexistent" -- normal "${H[@]}" --zeta 1e-6 --plot /nonexistent/x.svg
refused "/nonexistent" -- history "${H[@]}" --friction 0.3 --path p1.csv --plot /nonexistent/x.svg
refused "/nonexistent" -- traction "${H[@]}" --friction 0.3 --path p1.csv --step 2 --plot /nonexistent/x.svg
refused "/nonexistent" -- impact "${H[@]}" --mass 0.03 --friction 0.3 --vn 0.1 --psi 1 --plot /nonexistent/x.svg
mkdir folder.svg
refused "not a regular file" -- normal "${H[@]}" --zeta 1e-6 --plot folder.svg
refused "/nonexistent" -- "${table[@]}" --output /nonexistent/t.csv
if [[ -w /dev/full ]]; then
  "$elfric" normal "${H[@]}" --zeta 1e-6 >/dev/full 2>err; rc=$?
  [[ $rc -eq 2 && $(wc -l <err) -eq 1 ]] && grep -q stdout err && report ok "stdout on /dev/full -> $(cat err)" \
    || report FAIL "stdout on /dev/full: rc=$rc, $(cat err)"
fi
# 20. silent acceptance
refused "--max-nodes" -- table --law hertz --param R=5 --body E=210000,nu=0.3 --friction 0.3 --zeta 0.001:0.002:3 \
  --xi 0:0.0008:3 --target-error 1e-3 --max-nodes -1
printf 'zeta,xi,zeta\n1e-6,0,2e-6\n' >dup.csv
refused "twice" -- history "${H[@]}" --friction 0.3 --path dup.csv
refused "--points" -- traction "${H[@]}" --friction 0.3 --path p1.csv --step 2 --points 2000000000
refused "out of range" -- normal "${H[@]}" --zeta 1e400
refused "out of range" -- history "${H[@]}" --friction 1e400 --path p1.csv
printf '\xEF\xBB\xBFzeta,xi\n1e-6,0\n' >bom.csv
refused 'uFEFF' -- history "${H[@]}" --friction 0.3 --path bom.csv
printf '\x01\x02\x1b[31m\xff\xfe\n1,2\n' >garbage.csv
refused '\x1B' -- history "${H[@]}" --friction 0.3 --path garbage.csv
refused "approach zeta" -- scene --zeta 1e200
exit $fail
