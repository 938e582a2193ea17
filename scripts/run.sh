#!/usr/bin/env bash
# Set-up, Release build in build/, then the main job: the default scene (elfric with no arguments).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
build/cli/elfric
