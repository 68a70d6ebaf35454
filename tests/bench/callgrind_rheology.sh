#!/usr/bin/env bash
# Instructions per cell of each kernel row of bench_rheology, counted by callgrind (repeatable on a
# loaded machine, unlike wall times): one valgrind run per row, collecting inside evaluate() only.
# valgrind 3.19 does not run AVX-512 (the CPU it shows has none), so the rows are the per-cell
# kernel, the SSE2 and the AVX2+FMA batch.
#   tests/bench/callgrind_rheology.sh build/tests/bench/bench_rheology [CELLS]
set -euo pipefail
bench=${1:?usage: callgrind_rheology.sh BENCH_RHEOLOGY [CELLS]}
cells=${2:-100000}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
kernels=("Drucker-Prager" "Drucker-Prager with mu(I)" "Drucker-Prager with regularised mu(I)"
  "Mohr-Coulomb" "Mohr-Coulomb with mu(I)" "Mohr-Coulomb with regularised mu(I)"
  "Matsuoka-Nakai" "Matsuoka-Nakai with mu(I)" "Matsuoka-Nakai with regularised mu(I)"
  "Mohr-Coulomb at theta = +-30 deg")
printf '%-42s %10s %10s %10s\n' "instructions per cell" "per cell" "SSE2" "AVX2+FMA"
for k in "${kernels[@]}"; do
  row=()
  for entry in "per cell" "batch baseline" "batch avx2+fma"; do
    f="$out/cg.out"
    valgrind --tool=callgrind --toggle-collect='*evaluate*' --callgrind-out-file="$f" \
      "$bench" --cells "$cells" --reps 1 --only "$k, $entry" >/dev/null 2>&1
    ir=$(awk '/^(summary|totals):/ {print $2; exit}' "$f")
    row+=("$(awk -v a="$ir" -v n="$cells" 'BEGIN {printf "%.1f", a / n}')")
  done
  printf '%-42s %10s %10s %10s\n' "$k" "${row[@]}"
done
