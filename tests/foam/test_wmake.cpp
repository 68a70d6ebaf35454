// granvisc foam tests: the viscosity plug-in, as written into a case, compiles with wmake
// against Debian's OpenFOAM v1912 (headers and wmake from install-openfoam.sh). This test is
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

    const std::string cmd = "bash -c 'set +eu; . \"" + (ft::openfoam_cache() / "wmake-env.sh").string() +
                            "\"; export FOAM_USER_LIBBIN=\"" + ft::plugin_library_path().parent_path().string() +
                            "\"; wmake libso'";
    const int rc = ft::run(dir / "plugin", cmd, "log.wmake");
    const std::string log = ft::read_text(dir / "plugin" / "log.wmake");
    INFO(log);
    REQUIRE(rc == 0);
    REQUIRE(ft::fs::exists(ft::plugin_library_path()));
    CHECK(log.find("warning:") == std::string::npos);
    CHECK(log.find("error") == std::string::npos);
}
