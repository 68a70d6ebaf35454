// io: output targets are checked before any work; a staging folder named in a message exists;
// the staging folders of killed runs are found.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "granvisc/io/files.hpp"

namespace fs = std::filesystem;
namespace io = granvisc::io;

namespace {
/// A fresh empty folder for one test, the current folder while it lives.
struct Scratch {
    fs::path dir, old;
    explicit Scratch(const std::string& name) {
        dir = fs::temp_directory_path() / ("granvisc-io-" + name + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        old = fs::current_path();
        fs::current_path(dir);
    }
    ~Scratch() {
        fs::current_path(old);
        fs::remove_all(dir);
    }
};

std::string refusal(const std::string& what, const std::string& path, io::TargetKind kind, bool force = false) {
    try {
        io::check_output_target(what, path, kind, force);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("check_output_target: bad targets are refused naming the path as typed", "[io]") {
    Scratch s("targets");
    using K = io::TargetKind;
    CHECK(refusal("--svg", "", K::file) == "--svg '': expected a file name");
    CHECK_THAT(refusal("--svg", "/nonexistent/x.svg", K::file), Catch::Contains("'/nonexistent' does not exist"));
    CHECK_THAT(refusal("--svg", "d/", K::file), Catch::Contains("ends in '/'"));
    CHECK_THAT(refusal("--out", ".", K::folder), Catch::Contains("'.'"));
    CHECK_THAT(refusal("--out", "..", K::folder), Catch::Contains("names an existing folder itself"));
    CHECK_THAT(refusal("--out", "/", K::folder), Catch::Contains("names an existing folder itself"));
    CHECK_THAT(refusal("--out", "a/./", K::folder), Catch::Contains("names an existing folder itself"));
    // a virtual file system: the folder exists but nothing can be created in it (even as root)
    CHECK_THAT(refusal("--svg", "/proc/x.svg", K::file), Catch::Contains("'/proc' is not writable"));
    std::ofstream("file.txt") << "x";
    fs::create_directories("full");
    std::ofstream("full/y") << "y";
    fs::create_directories("empty");
    CHECK_THAT(refusal("--svg", "file.txt", K::file), Catch::Contains("--force"));
    CHECK(refusal("--svg", "file.txt", K::file, true).empty());
    CHECK_THAT(refusal("--svg", "full", K::file, true), Catch::Contains("is a folder"));
    CHECK_THAT(refusal("--out", "file.txt", K::folder, true), Catch::Contains("is not a folder"));
    CHECK_THAT(refusal("--out", "full", K::folder), Catch::Contains("--force"));
    CHECK_THAT(refusal("--out", "file.txt/sub", K::folder), Catch::Contains("is not a folder"));
    CHECK_THAT(refusal("--svg", "/dev/null", K::file, true), Catch::Contains("not a regular file"));
    CHECK(refusal("--out", "full", K::folder, true).empty());
    CHECK(refusal("--out", "empty", K::folder).empty());
    // a folder's trailing slashes are dropped: "new//" is "new"
    CHECK(io::check_output_target("--out", "new//", K::folder, false) == fs::path("new"));
    CHECK(!fs::exists("new"));  // checking creates nothing
    CHECK(fs::directory_iterator(".") != fs::directory_iterator());
    int entries = 0;
    for (const auto& e : fs::directory_iterator("."))
        entries += e.path().filename().string().rfind(".granvisc-probe", 0) == 0;
    CHECK(entries == 0);  // the writability probe is removed
}

TEST_CASE("StagedFolder: a trailing slash stages beside the folder and commits into it", "[io]") {
    Scratch s("slash");
    {
        io::StagedFolder f("out/", false);
        CHECK(f.staging().parent_path() == fs::current_path());
        io::write_file_atomic(f.file("a.txt"), "a");
        f.commit();
    }
    CHECK(fs::exists("out/a.txt"));
    CHECK(fs::directory_iterator(".")->path().filename() == "out");
}

TEST_CASE("StagedFolder: a folder that appears during the run keeps the result in the staging folder it names",
          "[io]") {
    Scratch s("appears");
    fs::path staging;
    std::string message;
    {
        io::StagedFolder f("out", false);
        staging = f.staging();
        io::write_file_atomic(f.file("result.txt"), "the work");
        fs::create_directories("out");
        std::ofstream("out/other") << "another process's";
        try {
            f.commit();
        } catch (const std::runtime_error& e) {
            message = e.what();
        }
    }
    REQUIRE(!message.empty());
    CHECK_THAT(message, Catch::Contains(staging.string()));
    CHECK(fs::exists(staging / "result.txt"));  // named, so kept
    CHECK(fs::exists("out/other"));             // the other folder untouched
}

TEST_CASE("StagedFolder: never committed (an error, a signal handled): the staging folder is removed", "[io]") {
    Scratch s("uncommitted");
    fs::path staging;
    {
        io::StagedFolder f("out", false);
        staging = f.staging();
        io::write_file_atomic(f.file("x"), "x");
    }
    CHECK(!fs::exists(staging));
    CHECK(!fs::exists("out"));
}

TEST_CASE("stale_staging_folders: the staging folders of processes that are gone, not of live ones", "[io]") {
    Scratch s("stale");
    // pid 2^22 + 1 is above Linux's pid_max limit (2^22): never a live process
    fs::create_directories(".run.tmp-4194305-0/vtk");
    fs::create_directories(".run.tmp-4194305-1.old");
    fs::create_directories(".run.tmp-" + std::to_string(::getppid()) + "-0");  // alive: the parent
    fs::create_directories(".other.tmp-4194305-0");                            // another target
    fs::create_directories(".run.tmp-x-0");                                    // not a staging name
    auto stale = io::stale_staging_folders("run");
    std::sort(stale.begin(), stale.end());
    REQUIRE(stale.size() == 2);
    CHECK(stale[0].filename() == ".run.tmp-4194305-0");
    CHECK(stale[1].filename() == ".run.tmp-4194305-1.old");
    CHECK(io::stale_staging_folders("run/").size() == 2);
}
