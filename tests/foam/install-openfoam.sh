#!/usr/bin/env bash
# Install the real OpenFOAM (Debian's v1912 package) and the chain needed to compile granvisc's
# viscosity plug-in against it (wmake + the headers of Debian's source package), following
# ../shared/openfoam.md. Idempotent: each step is skipped when its result is already present.
#
#   tests/foam/install-openfoam.sh [CACHE]      (CACHE defaults to /opt/granvisc-openfoam,
#                                                or $GRANVISC_OPENFOAM_CACHE)
#
# Results:
#   /usr/bin/{blockMesh,checkMesh,setFields,interFoam,...}  from `apt-get install openfoam`
#   CACHE/openfoam-OpenFOAM-v1912.200626/   wmake (built), etc/, bin/, src/ with lnInclude/
#   CACHE/wmake-env.sh                       `source` it (set +eu first) to get wmake on PATH
#   CACHE/.complete                          written last; its presence means "all done"
# Running the solvers needs only WM_PROJECT_DIR=/usr/share/openfoam (the package's bashrc is
# broken: never source it). Needs root (apt-get) and the Debian apt mirrors; nothing else.
set -euo pipefail

CACHE=${1:-${GRANVISC_OPENFOAM_CACHE:-/opt/granvisc-openfoam}}
TOP=openfoam-OpenFOAM-v1912.200626
ORIG=openfoam_1912.200626.orig.tar.bz2

log() { echo "install-openfoam: $*" >&2; }

# 1. The binary package.
if ! command -v blockMesh >/dev/null 2>&1 || ! command -v interFoam >/dev/null 2>&1; then
    log "installing Debian's openfoam package"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y openfoam >&2 || { apt-get update >&2 && apt-get install -y openfoam >&2; }
fi
# bzip2 unpacks the source tarball below; a bare Debian image may lack it.
if ! command -v bzip2 >/dev/null 2>&1; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y bzip2 >&2 || { apt-get update >&2 && apt-get install -y bzip2 >&2; }
fi
for tool in blockMesh checkMesh setFields interFoam multiphaseInterFoam foamDictionary decomposePar; do
    command -v "$tool" >/dev/null 2>&1 || { log "error: $tool missing after installing openfoam"; exit 1; }
done

if [ -f "$CACHE/.complete" ]; then
    log "wmake chain already present in $CACHE"
    exit 0
fi

# 2. The source package (headers + wmake), fetched with a private apt configuration.
mkdir -p "$CACHE"
if [ ! -f "$CACHE/$ORIG" ]; then
    W=$(mktemp -d)
    trap 'rm -rf "$W"' EXIT
    mkdir -p "$W/sl" "$W/lists/partial" "$W/cache/archives/partial"
    if [ -f /etc/apt/sources.list.d/debian.sources ]; then   # deb822 (Debian 12's default)
        sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources > "$W/sl/src.sources"
    elif [ -f /etc/apt/sources.list ]; then                   # classic one-line format
        sed -n 's/^deb \(.*\)$/deb-src \1/p' /etc/apt/sources.list > "$W/sl/src.list"
    else
        log "error: no apt sources found (/etc/apt/sources.list.d/debian.sources or /etc/apt/sources.list)"
        exit 1
    fi
    APTO=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$W/sl"
          -o Dir::State::Lists="$W/lists" -o Dir::Cache="$W/cache")
    log "downloading Debian's openfoam source package"
    apt-get "${APTO[@]}" update >&2
    (cd "$W" && apt-get "${APTO[@]}" source --download-only openfoam >&2)
    mv "$W/$ORIG" "$CACHE/$ORIG.part" && mv "$CACHE/$ORIG.part" "$CACHE/$ORIG"
fi

# 3. Unpack the parts needed (fresh every time this step runs: a half unpack is never reused).
rm -rf "${CACHE:?}/$TOP"
log "unpacking wmake, etc, bin and src/{OpenFOAM,OSspecific/POSIX,finiteVolume,meshTools,transportModels}"
tar xjf "$CACHE/$ORIG" -C "$CACHE" $TOP/wmake $TOP/etc $TOP/bin $TOP/META-INFO \
    $TOP/src/OpenFOAM $TOP/src/OSspecific/POSIX $TOP/src/finiteVolume $TOP/src/meshTools \
    $TOP/src/transportModels

cat > "$CACHE/wmake-env.sh" <<ENV
# source with 'set +eu' (OpenFOAM's bashrc fails under set -u / set -e); puts wmake on PATH
export USER=\${USER:-\$(id -un)}
source "$CACHE/$TOP/etc/bashrc"
ENV

# 4. Build wmake's helpers and the lnInclude folders.
(
    set +eu
    # shellcheck disable=SC1091
    source "$CACHE/wmake-env.sh"
    set -eu
    cd "$WM_PROJECT_DIR/wmake/src" && ./Allmake >&2
    for d in OpenFOAM OSspecific/POSIX finiteVolume meshTools transportModels/incompressible \
             transportModels/twoPhaseMixture transportModels/interfaceProperties; do
        [ -d "$FOAM_SRC/$d" ] && wmakeLnInclude -u "$FOAM_SRC/$d" >&2
    done
)
date -u +%FT%TZ > "$CACHE/.complete"
log "done: $CACHE"
