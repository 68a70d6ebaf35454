#!/bin/sh
# Install the built tree into a fresh prefix, build the consumer project against it with
# find_package(granvisc), and check the consumer's viscosities (per cell and batch) against the
# installed CLI's `granvisc element --tensor ... --json` to 1e-13 relative.
# Usage: check_install.sh BUILD_DIR WORK_DIR CONSUMER_SRC CXX [LAUNCHER]
set -eu
build=$1 work=$2 src=$3 cxx=$4 launcher=${5:-}
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/granvisc include/granvisc/rheology/rheology.hpp include/granvisc/rheology/batch.hpp \
         lib/cmake/granvisc/granvisc-config.cmake lib/cmake/granvisc/granvisc-config-version.cmake \
         lib/cmake/granvisc/granvisc-targets.cmake; do
  test -e "$prefix/$f" || { echo "not installed: $f"; exit 1; }
done
set -- -S "$src" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
       -DCMAKE_PREFIX_PATH="$prefix"
if [ -n "$launcher" ]; then set -- "$@" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"; fi
cmake "$@" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
version=$("$prefix/bin/granvisc" --version)
test "$version" = "granvisc $(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$prefix/lib/cmake/granvisc/granvisc-config-version.cmake")" \
  || { echo "granvisc --version says '$version', the package another version"; exit 1; }
for t in "-2 1 1 0 0 0|1000" "0.3 -0.1 -0.2 0.25 -0.05 0.12|250" "1.1547 -0.57735 -0.57735 0 0 0|1"; do
  tensor=${t%|*} p=${t#*|}
  "$work/consumer/consumer" $tensor "$p" > "$work/consumer.txt"
  "$prefix/bin/granvisc" element --tensor "$tensor" --p "$p" --models dp,mc,mn --json > "$work/cli.json"
  python3 - "$work/consumer.txt" "$work/cli.json" <<'PY'
import json, sys
mine = {l.split()[0]: [float(x) for x in l.split()[1:]] for l in open(sys.argv[1])}
cli = {r["model"]: r["nu"] for r in json.load(open(sys.argv[2]))["results"]}
assert sorted(mine) == sorted(cli) == ["dp", "mc", "mn"], (mine, cli)
for m, (nu, nu_batch) in mine.items():
    for v in (nu, nu_batch):
        rel = abs(v - cli[m]) / abs(cli[m])
        assert rel <= 1e-13, f"{m}: consumer {v!r} against the CLI's {cli[m]!r} (relative {rel:.1e})"
    print(m, nu, nu_batch, cli[m])
PY
done
