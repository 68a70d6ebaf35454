#!/bin/sh
# Install the built tree into a fresh prefix, check what it holds (the command, the kernel, the
# CMake package, the C library with its versioned soname, the JSON schemas, the bash and zsh
# completions, the docs), build the consumer project against it with find_package(granvisc), and
# check the consumer's viscosities (per cell and batch) against the installed CLI's
# `granvisc element --tensor ... --json` to 1e-13 relative.
# Usage: check_install.sh BUILD_DIR WORK_DIR CONSUMER_SRC CXX [LAUNCHER]
set -eu
build=$1 work=$2 src=$3 cxx=$4 launcher=${5:-}
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
version=$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$prefix/lib/cmake/granvisc/granvisc-config-version.cmake")
soversion=${version%.*}
for f in bin/granvisc include/granvisc/rheology/rheology.hpp include/granvisc/rheology/batch.hpp \
         lib/cmake/granvisc/granvisc-config.cmake lib/cmake/granvisc/granvisc-config-version.cmake \
         lib/cmake/granvisc/granvisc-targets.cmake include/granvisc.h lib/libgranvisc_c.so \
         "lib/libgranvisc_c.so.$soversion" "lib/libgranvisc_c.so.$version" \
         share/bash-completion/completions/granvisc share/zsh/site-functions/_granvisc \
         share/doc/granvisc/README.md share/doc/granvisc/CHANGELOG.md share/doc/granvisc/solver1d/README.md; do
  test -e "$prefix/$f" || { echo "not installed: $f"; exit 1; }
done
# every schema and every module README of the source tree
src_top=$(cd "$src/../../.." && pwd)
for f in "$src_top"/app/schemas/*.json; do
  cmp -s "$f" "$prefix/share/granvisc/schemas/${f##*/}" || { echo "not installed: share/granvisc/schemas/${f##*/}"; exit 1; }
done
for f in "$src_top"/lib/README.md "$src_top"/lib/*/README.md; do
  m=${f#"$src_top"/}
  cmp -s "$f" "$prefix/share/doc/granvisc/$m" || { echo "not installed: share/doc/granvisc/$m"; exit 1; }
done
# the library's soname carries the version (0.x: major.minor), and the completions are the command's
readelf -d "$prefix/lib/libgranvisc_c.so" | grep -q "(SONAME).*\[libgranvisc_c\.so\.$soversion\]" \
  || { echo "libgranvisc_c.so: soname is not libgranvisc_c.so.$soversion"; readelf -d "$prefix/lib/libgranvisc_c.so"; exit 1; }
"$prefix/bin/granvisc" completion bash | cmp -s - "$prefix/share/bash-completion/completions/granvisc" \
  || { echo "the installed bash completion is not granvisc completion bash's"; exit 1; }
"$prefix/bin/granvisc" completion zsh | cmp -s - "$prefix/share/zsh/site-functions/_granvisc" \
  || { echo "the installed zsh completion is not granvisc completion zsh's"; exit 1; }
set -- -S "$src" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
       -DCMAKE_PREFIX_PATH="$prefix"
if [ -n "$launcher" ]; then set -- "$@" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"; fi
cmake "$@" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
says=$("$prefix/bin/granvisc" --version)
test "$says" = "granvisc $version" || { echo "granvisc --version says '$says', the package $version"; exit 1; }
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
