// granvisc foam tests: running the real OpenFOAM (Debian's v1912) and reading what it writes.
//
// Policy: these tests never skip. If OpenFOAM or the wmake chain is missing, require_openfoam()
// fails the test with a message telling to run tests/foam/install-openfoam.sh (and, for the run
// tests, if the plug-in library of the wmake test is missing, with a message saying so).
// The environment OpenFOAM needs is set here: WM_PROJECT_DIR=/usr/share/openfoam (unless set)
// and FOAM_SIGFPE=true (floating-point trapping on, so a NaN or a division by zero in the
// plug-in kills the run instead of being clipped).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace granvisc::foam::test {

namespace fs = std::filesystem;

/// Folder the OpenFOAM tests work in (inside the build tree).
fs::path work_dir();
/// The plug-in library built by the wmake test and used by the run tests.
fs::path plugin_library_path();
/// Cache folder of install-openfoam.sh (GRANVISC_OPENFOAM_CACHE or /opt/granvisc-openfoam).
fs::path openfoam_cache();

/// Empty when OpenFOAM and the wmake chain are usable; otherwise what is missing and what to do.
std::string openfoam_missing();

/// Fails the current test (Catch2 FAIL) with what is missing and what to do when OpenFOAM, the
/// wmake chain or the plug-in library built by the wmake test is missing; the run tests call it
/// first.
void require_openfoam();

/// Run `command` in `dir` with the OpenFOAM environment, stdout+stderr into dir/log; exit code.
int run(const fs::path& dir, const std::string& command, const std::string& log);

std::string read_text(const fs::path& file);

/// A field file's internalField as a flat list (ncomp values per cell): "uniform v" is
/// expanded to n_cells copies when n_cells > 0.
std::vector<double> read_internal_field(const fs::path& file, int ncomp, std::size_t n_cells = 0);

/// A plain OpenFOAM list file such as constant/polyMesh/points: N ( (x y z) ... ).
std::vector<double> read_list_file(const fs::path& file, int ncomp);

/// The case's time folders (numeric names other than 0), sorted by time.
std::vector<fs::path> time_dirs(const fs::path& case_dir);

}  // namespace granvisc::foam::test
