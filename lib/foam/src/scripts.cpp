// granvisc foam: the case's Allrun and Allclean scripts.
//
// Allrun: (1) builds the viscosity plug-in once with wmake into plugin/lib (wmake from the
// calling environment, or on Debian from the cache written by granvisc's
// tests/foam/install-openfoam.sh, $GRANVISC_OPENFOAM_CACHE, default /opt/granvisc-openfoam);
// (2) blockMesh (after removing an old constant/polyMesh, which a failed blockMesh would leave)
// and checkMesh, which must report "Mesh OK." (checkMesh exits 0 even when checks fail);
// (3) setFields; (4) the solver, serial or decomposePar + mpirun + reconstructPar.
// Runs need only WM_PROJECT_DIR (default /usr/share/openfoam, Debian's package).
// `./Allrun plugin` stops after (1).
#include "format.hpp"
#include "granvisc/foam/dictionaries.hpp"

namespace granvisc::foam {

std::string allrun(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    const std::string solver = solver_name(o.solver);
    const std::string n = std::to_string(o.procs);
    std::string s =
        "#!/bin/bash\n"
        "# granvisc collapse case '" + c.name + "', sand model " + plugin_model_name(c.sand.surface) +
        ", solver " + solver + ", " + n + " process(es).\n"
        "# Logs go to log.<step>; the script stops at the first failing step.\n"
        "# './Allrun plugin' only builds the viscosity plug-in.\n"
        "cd \"${0%/*}\" || exit 1\n"
        "CASE=\"$PWD\"\n"
        "export WM_PROJECT_DIR=\"${WM_PROJECT_DIR:-/usr/share/openfoam}\"\n"
        "fail() { echo \"Allrun: $*\" >&2; exit 1; }\n"
        "step() { local log=\"log.$1\"; echo \"Allrun: $*\" >&2; \"$@\" > \"$log\" 2>&1 || fail \"$1 failed, see $log\"; }\n"
        "\n"
        "# 1. The viscosity plug-in (granvisc's rheology kernel), built once into plugin/lib\n"
        "if [ ! -f \"" + std::string(plugin_library) + "\" ]; then\n"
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
        "    [ -f \"" + std::string(plugin_library) + "\" ] || fail \"wmake wrote no library, see log.wmake\"\n"
        "fi\n"
        "[ \"$1\" = plugin ] && exit 0\n"
        "\n"
        "# 2. The wedge mesh\n"
        "rm -rf constant/polyMesh\n"
        "step blockMesh\n"
        "step checkMesh\n"
        "grep -q \"Mesh OK.\" log.checkMesh || fail \"checkMesh did not report 'Mesh OK.', see log.checkMesh\"\n"
        "\n"
        "# 3. The initial sand\n"
        "step setFields\n"
        "\n"
        "# 4. The solver\n"
        "if [ " + n + " -gt 1 ]; then\n"
        "    MPIFLAGS=\"\"\n"
        "    [ \"$(id -u)\" = 0 ] && MPIFLAGS=\"$MPIFLAGS --allow-run-as-root\"\n"
        "    [ " + n + " -gt \"$(nproc)\" ] && MPIFLAGS=\"$MPIFLAGS --oversubscribe\"\n"
        "    step decomposePar -force\n"
        "    echo \"Allrun: mpirun -np " + n + " " + solver + " -parallel\" >&2\n"
        "    mpirun $MPIFLAGS -np " + n + " " + solver + " -parallel > log." + solver +
        " 2>&1 || fail \"" + solver + " failed, see log." + solver + "\"\n"
        "    step reconstructPar\n"
        "else\n"
        "    step " + solver + "\n"
        "fi\n"
        "echo \"Allrun: done\" >&2\n";
    return s;
}

std::string allclean() {
    return "#!/bin/bash\n"
           "# Remove what Allrun made except the plug-in library: results, mesh, logs.\n"
           "cd \"${0%/*}\" || exit 1\n"
           "for d in [0-9]*; do\n"
           "    [ \"$d\" = 0 ] || [ ! -d \"$d\" ] || rm -rf \"$d\"\n"
           "done\n"
           "rm -rf processor* constant/polyMesh postProcessing log.*\n";
}

}  // namespace granvisc::foam
