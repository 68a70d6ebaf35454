// granvisc foam tests: the viscosity plug-in, as written into a case, compiles with wmake
// against Debian's OpenFOAM v1912 (headers and wmake from install-openfoam.sh), built by the
// case's own `./Allrun plugin`. This test is
// the CTest fixture that provides the library to the run tests (test_openfoam.cpp).
#include <catch2/catch.hpp>

#include "granvisc/foam/case_writer.hpp"
#include "openfoam_helpers.hpp"

using namespace granvisc;
namespace ft = granvisc::foam::test;

TEST_CASE("the plug-in written into a case compiles with wmake, without warnings", "[openfoam][wmake]") {
    const std::string missing = ft::openfoam_missing();
    if (!missing.empty()) FAIL(missing);

    ft::fs::create_directories(ft::work_dir());
    const ft::fs::path dir = ft::work_dir() / "plugin-build";
    foam::write_case(collapse::preset("cylinder-low"), foam::OpenfoamOptions{}, dir, true);
    ft::fs::remove(ft::plugin_library_path());
    ft::fs::create_directories(ft::plugin_library_path().parent_path());

    // the case's own Allrun builds the plug-in (wmake libso into plugin/lib)
    const int rc = ft::run(dir, "./Allrun plugin", "log.Allrun");
    INFO(ft::read_text(dir / "log.Allrun"));
    const std::string log = ft::read_text(dir / "log.wmake");
    INFO(log);
    REQUIRE(rc == 0);
    const ft::fs::path lib = dir / "plugin" / "lib" / "libgranularViscosity.so";
    REQUIRE(ft::fs::exists(lib));
    CHECK_FALSE(ft::fs::exists(dir / "constant" / "polyMesh"));  // 'plugin' stops after the build
    ft::fs::copy_file(lib, ft::plugin_library_path(), ft::fs::copy_options::overwrite_existing);
    CHECK(log.find("warning:") == std::string::npos);
    CHECK(log.find("error") == std::string::npos);
}
