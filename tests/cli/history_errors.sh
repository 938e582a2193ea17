#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# elfric history on bad path files: one line on stderr naming file, line and column; exit 2; no stdout.
set -u
elfric=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
law=(--law hertz --param R=0.005 --body E=2.1e11,nu=0.3)

expect_error() {  # name, expected stderr fragment, file content, [extra args]
  local name=$1 fragment=$2 content=$3
  shift 3
  printf '%b' "$content" > "$dir/$name.csv"
  "$elfric" history "${law[@]}" --friction "${friction:-0.3}" --path "$dir/$name.csv" "$@" > "$dir/out" 2> "$dir/err"
  local rc=$?
  local lines
  lines=$(wc -l < "$dir/err")
  if [ "$rc" -ne 2 ] || [ -s "$dir/out" ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$fragment" "$dir/err"; then
    echo "FAIL $name: rc=$rc stdout=$(wc -c < "$dir/out")B stderr=$(cat "$dir/err")"
    fail=1
  else
    echo "pass $name: $(cat "$dir/err")"
  fi
}

expect_error missing_column "must name the columns zeta and xi" 'zeta,x\n1e-6,0\n'
expect_error not_a_number "$dir/not_a_number.csv:3: column xi = 'abc'" 'zeta,xi\n1e-6,0\n1e-6,abc\n'
expect_error nan "$dir/nan.csv:2: column zeta = 'nan'" 'zeta,xi\nnan,0\n'
expect_error empty "empty file" ''
expect_error no_rows "no data rows" '# only a comment\nzeta,xi\n'
expect_error ragged "$dir/ragged.csv:3: 1 columns" 'zeta,xi\n1e-6,0\n1e-6\n'
expect_error force_slides "$dir/force_slides.csv:3: force control" 'Fz,Fx\n10,0\n10,4\n' --control force
expect_error bad_control "--control = 'torque'" 'zeta,xi\n1e-6,0\n' --control torque
expect_error bad_capacity "--capacity = 5" 'zeta,xi\n1e-6,0\n' --capacity 5
friction=-1 expect_error bad_friction "--friction = -1" 'zeta,xi\n1e-6,0\n'
expect_error merge_rule_without_capacity "--merge-rule force_relative needs --capacity" 'zeta,xi\n1e-6,0\n' \
  --merge-rule force_relative
expect_error bad_merge_rule "--merge-rule = 'fast' must be least_bound or force_relative" 'zeta,xi\n1e-6,0\n' \
  --capacity 4 --merge-rule fast
expect_error merge_rule_vector "two-component paths (zeta,xi_x,xi_y) have no merge rule" \
  'zeta,xi_x,xi_y\n1e-6,0,0\n' --capacity 16 --bands --merge-rule least_bound
"$elfric" history "${law[@]}" --friction 0.3 --path "$dir/does_not_exist.csv" > "$dir/out" 2> "$dir/err"
if [ $? -ne 2 ] || ! grep -qF "cannot open" "$dir/err"; then echo "FAIL missing file"; fail=1; else echo "pass missing file"; fi

# --merge-rule on an impact-like path (zeta = 5 um sin(pi t), 200 steps, xi oblique with a reversal):
# a full capacity-4 stack merges, and the two rules give different Fx; least_bound is the default.
awk 'BEGIN { pi = atan2(0, -1); s = 0.3 * 1.7 / 1.4 * 5e-6; print "zeta,xi"
  for (k = 1; k < 200; k++) { t = k / 200; printf "%.17g,%.17g\n", 5e-6 * sin(pi * t), s * (0.5 * sin(2 * pi * t) + 0.4 * t) } }' \
  > "$dir/impact.csv"
run_rule() { "$elfric" history "${law[@]}" --friction 0.3 --path "$dir/impact.csv" --capacity 4 "$@" | cut -d, -f4; }
least=$(run_rule --merge-rule least_bound); relative=$(run_rule --merge-rule force_relative); default=$(run_rule)
if [ "$(echo "$relative" | wc -l)" -ne 200 ] || [ "$least" = "$relative" ] || [ "$least" != "$default" ]; then
  echo "FAIL --merge-rule: $(echo "$relative" | wc -l) rows, rules differ: $([ "$least" != "$relative" ] && echo yes)"
  fail=1
else
  echo "pass --merge-rule (least_bound and force_relative differ on the impact path)"
fi

# A good file with comments, from stdin, gives one row per vertex.
rows=$(printf '# a comment\nzeta,xi\n1e-6,0\n\n1e-6,1e-7\n' | "$elfric" history "${law[@]}" --friction 0.3 --path - | wc -l)
if [ "$rows" -ne 3 ]; then echo "FAIL stdin rows: $rows"; fail=1; else echo "pass stdin"; fi
expect_error bad_plot "plot.txt" 'zeta,xi\n1e-6,0\n' --plot "$dir/plot.txt"

# --plot renders the loop through gnuplot (a PNG file with the PNG signature) and still prints the CSV.
printf 'zeta,xi\n1e-6,0\n1e-6,1e-7\n1e-6,-1e-7\n' > "$dir/loop.csv"
rows=$("$elfric" history "${law[@]}" --friction 0.3 --path "$dir/loop.csv" --plot "$dir/loop.png" | wc -l)
if [ "$rows" -ne 4 ] || [ "$(head -c 4 "$dir/loop.png" | tail -c 3)" != "PNG" ]; then
  echo "FAIL --plot: rows=$rows"; fail=1
else
  echo "pass --plot"
fi
exit $fail
