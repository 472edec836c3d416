#!/usr/bin/env bash
# Runs the benchmarks of the issues' sizes; prints markdown tables (recorded in bench/RESULTS.md).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
echo "## Model 3 on the built-in wheel ($(date -u +%Y-%m-%d), $(nproc) cores)"
echo
"$build/bench/bench_axi" "$@"
