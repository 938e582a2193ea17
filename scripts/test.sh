#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set-up, then the whole test suite twice: a Release build in build/ and an
# AddressSanitizer + UBSan build in build-asan/ (-DELFRIC_SANITIZE=ON), which leaves out the
# tests labelled `long` (ctest -LE long).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for dir in build build-asan; do
  sanitize=OFF
  skip_long=()
  [[ $dir == build-asan ]] && sanitize=ON && skip_long=(-LE long)
  echo "== $dir (ELFRIC_SANITIZE=$sanitize)"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DELFRIC_BUILD_TESTS=ON -DELFRIC_BUILD_BENCH=ON -DELFRIC_SANITIZE=$sanitize
  cmake --build "$dir" -j2
  (cd "$dir" && ctest --output-on-failure -j2 "${skip_long[@]}")
done
