// The granvisc command as a whole: help, version, exit codes.
#include <catch2/catch.hpp>

#include "run_cli.hpp"

using granvisc::test::run_cli;

TEST_CASE("granvisc --help and --version exit 0 naming the subcommands, the norm and the version", "[cli]") {
    const auto h = run_cli("--help");
    CHECK(h.code == 0);
    CHECK_THAT(h.out, Catch::Contains("element"));
    CHECK_THAT(h.out, Catch::Contains("sqrt(tr(A^2)/2)"));
    const auto v = run_cli("--version");
    CHECK(v.code == 0);
    CHECK_THAT(v.out, Catch::StartsWith("granvisc "));
    const auto e = run_cli("element --help");
    CHECK(e.code == 0);
    CHECK_THAT(e.out, Catch::Contains("Examples:"));
    CHECK_THAT(e.out, Catch::Contains("--table1"));
}

TEST_CASE("no subcommand or an unknown one: exit code 2, one line on stderr, nothing on stdout", "[cli]") {
    for (const char* args : {"", "frobnicate", "element --no-such-flag"}) {
        const auto r = run_cli(args);
        INFO(args);
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        CHECK(granvisc::test::line_count(r.err) == 1);
    }
}
