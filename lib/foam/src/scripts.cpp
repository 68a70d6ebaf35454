// granvisc foam: the case's Allrun and Allclean scripts.
//
// Allrun [-np N] [plugin]:
//   -np N  the number of MPI processes; the case is decomposed for the --procs it was written
//          with (numberOfSubdomains in system/decomposeParDict), and any other N is refused
//          (exit 2, one line naming both numbers) before anything runs;
// (1) builds the viscosity plug-in once with wmake into plugin/lib (wmake from the
// calling environment, or on Debian from the cache written by granvisc's
// tests/foam/install-openfoam.sh, $GRANVISC_OPENFOAM_CACHE, default /opt/granvisc-openfoam);
// (2) blockMesh (after removing an old constant/polyMesh, which a failed blockMesh would leave)
// and checkMesh, which must report "Mesh OK." (checkMesh exits 0 even when checks fail);
// (3) 0/ restored from 0.orig/, setFields; (4) the solver, serial, or decomposePar + mpirun +
// reconstructPar.
// Runs need only WM_PROJECT_DIR (default /usr/share/openfoam, Debian's package).
// `./Allrun plugin` stops after (1). Allclean removes the results and restores 0/ from 0.orig/.
#include "format.hpp"
#include "granvisc/foam/dictionaries.hpp"

namespace granvisc::foam {

std::string allrun(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    const std::string solver = rheology::name_of(o.solver);
    const std::string n = std::to_string(o.procs);
    std::string s =
        "#!/bin/bash\n"
        "# granvisc collapse case '" +
        c.name + "', " + rheology::name_of(o.domain) + " domain, sand model " + plugin_model_name(c.sand.surface) +
        ", solver " + solver + ", decomposed for " + n + " process(es) (" + rheology::name_of(o.decomposition) +
        ").\n"
        "# Usage: ./Allrun [-np N] [plugin]   (N must be the " +
        n +
        " the case is decomposed for)\n"
        "# Logs go to log.<step>; the script stops at the first failing step.\n"
        "# './Allrun plugin' only builds the viscosity plug-in.\n"
        "cd \"${0%/*}\" || exit 1\n"
        "CASE=\"$PWD\"\n"
        "export WM_PROJECT_DIR=\"${WM_PROJECT_DIR:-/usr/share/openfoam}\"\n"
        "fail() { echo \"Allrun: $*\" >&2; exit 1; }\n"
        "usage() { echo \"Allrun: $*\" >&2; exit 2; }\n"
        "step() { local log=\"log.$1\"; echo \"Allrun: $*\" >&2; \"$@\" > \"$log\" 2>&1 || fail \"$1 failed, see "
        "$log\"; }\n"
        "\n"
        "NP_CASE=$(sed -n 's/^numberOfSubdomains[[:space:]]*\\([0-9][0-9]*\\);.*/\\1/p' system/decomposeParDict)\n"
        "[ -n \"$NP_CASE\" ] || fail \"no numberOfSubdomains in system/decomposeParDict\"\n"
        "NP=\"$NP_CASE\"\n"
        "ONLY_PLUGIN=\"\"\n"
        "while [ $# -gt 0 ]; do\n"
        "    case \"$1\" in\n"
        "        -np) [ $# -ge 2 ] || usage \"-np needs a number of processes\"; NP=\"$2\"; shift 2 ;;\n"
        "        plugin) ONLY_PLUGIN=1; shift ;;\n"
        "        *) usage \"unknown argument '$1': expected [-np N] [plugin]\" ;;\n"
        "    esac\n"
        "done\n"
        "case \"$NP\" in ''|*[!0-9]*) usage \"-np '$NP': expected a whole number of processes\" ;; esac\n"
        "[ \"$NP\" = \"$NP_CASE\" ] || usage \"-np $NP: the case is decomposed for $NP_CASE process(es)\" \\\n"
        "    \"(numberOfSubdomains in system/decomposeParDict); run ./Allrun -np $NP_CASE, or write the case\" \\\n"
        "    \"again with granvisc collapse --procs $NP\"\n"
        "\n"
        "# 1. The viscosity plug-in (granvisc's rheology kernel), built once into plugin/lib\n"
        "if [ ! -f \"" +
        std::string(plugin_library) +
        "\" ]; then\n"
        "    WMAKE_ENV=\"\"\n"
        "    if ! command -v wmake > /dev/null 2>&1; then\n"
        "        WMAKE_ENV=\"${GRANVISC_OPENFOAM_CACHE:-/opt/granvisc-openfoam}/wmake-env.sh\"\n"
        "        [ -f \"$WMAKE_ENV\" ] || fail \"wmake not found: source your OpenFOAM's etc/bashrc,\" \\\n"
        "            \"or on Debian run granvisc's tests/foam/install-openfoam.sh\"\n"
        "    fi\n"
        "    echo \"Allrun: wmake libso (plug-in)\" >&2\n"
        "    (\n"
        "        if [ -n \"$WMAKE_ENV\" ]; then set +eu; . \"$WMAKE_ENV\"; fi\n"
        "        export FOAM_USER_LIBBIN=\"$CASE/plugin/lib\"\n"
        "        cd plugin && wmake libso\n"
        "    ) > log.wmake 2>&1 || fail \"plug-in build failed, see log.wmake\"\n"
        "    [ -f \"" +
        std::string(plugin_library) +
        "\" ] || fail \"wmake wrote no library, see log.wmake\"\n"
        "fi\n"
        "[ -n \"$ONLY_PLUGIN\" ] && exit 0\n"
        "\n"
        "# 2. The mesh\n"
        "rm -rf constant/polyMesh\n"
        "step blockMesh\n"
        "step checkMesh\n"
        "grep -q \"Mesh OK.\" log.checkMesh || fail \"checkMesh did not report 'Mesh OK.', see log.checkMesh\"\n"
        "\n"
        "# 3. The initial fields from 0.orig, and the initial sand\n"
        "rm -rf 0 && cp -r 0.orig 0 || fail \"cannot restore 0 from 0.orig\"\n"
        "step setFields\n"
        "\n"
        "# 4. The solver\n"
        "if [ \"$NP\" -gt 1 ]; then\n"
        "    MPIFLAGS=\"\"\n"
        "    [ \"$(id -u)\" = 0 ] && MPIFLAGS=\"$MPIFLAGS --allow-run-as-root\"\n"
        "    [ \"$NP\" -gt \"$(nproc)\" ] && MPIFLAGS=\"$MPIFLAGS --oversubscribe\"\n"
        "    step decomposePar -force\n"
        "    echo \"Allrun: mpirun -np $NP " +
        solver +
        " -parallel\" >&2\n"
        "    mpirun $MPIFLAGS -np \"$NP\" " +
        solver + " -parallel > log." + solver + " 2>&1 || fail \"" + solver + " failed, see log." + solver +
        "\"\n"
        "    step reconstructPar\n"
        "else\n"
        "    step " +
        solver +
        "\n"
        "fi\n"
        "echo \"Allrun: done\" >&2\n";
    return s;
}

std::string allclean() {
    return "#!/bin/bash\n"
           "# Remove what Allrun made except the plug-in library (results, mesh, logs, processor*/),\n"
           "# and restore the initial fields 0/ from 0.orig/.\n"
           "cd \"${0%/*}\" || exit 1\n"
           "for d in [0-9]*; do   # the time folders other than 0 (not 0.orig)\n"
           "    case \"$d\" in 0|*[!0-9.eE+-]*) ;; *) [ -d \"$d\" ] && rm -rf \"$d\" ;; esac\n"
           "done\n"
           "rm -rf processor* constant/polyMesh postProcessing log.*\n"
           "rm -rf 0 && cp -r 0.orig 0\n";
}

}  // namespace granvisc::foam
