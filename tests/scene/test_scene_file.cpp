// scene::read_scene_file: refused before reading what is not a scene file; refused while
// reading, naming the key, what the JSON library would accept silently or crash on.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "granvisc/scene/scene.hpp"

namespace fs = std::filesystem;
namespace sc = granvisc::scene;

namespace {
fs::path scratch() {
    const fs::path d = fs::temp_directory_path() / ("granvisc-scene-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}
std::string write(const std::string& name, const std::string& text) {
    const fs::path p = scratch() / name;
    std::ofstream(p) << text;
    return p.string();
}
std::string refusal(const std::string& path) {
    try {
        sc::read_scene_file(path);
    } catch (const sc::SceneError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("read_scene_file: a folder, a FIFO, a device, a missing file are refused before reading", "[scene]") {
    const fs::path d = scratch();
    CHECK_THAT(refusal(d.string()), Catch::Contains("is a folder"));
    const std::string fifo = (d / "fifo").string();
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const auto t0 = std::chrono::steady_clock::now();
    CHECK_THAT(refusal(fifo), Catch::Contains("is not a regular file"));  // and does not block
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    CHECK_THAT(refusal("/dev/zero"), Catch::Contains("is not a regular file"));
    CHECK_THAT(refusal((d / "missing.json").string()), Catch::Contains("No such file"));
    // /proc/self/mem is a "regular file" that cannot be read from offset 0
    CHECK_THAT(refusal("/proc/self/mem"), Catch::Contains("cannot be read"));
    CHECK_THAT(refusal(write("empty.json", "")), Catch::Contains("not valid JSON"));
}

TEST_CASE("read_scene_file: nesting beyond the limit is refused without recursion, naming the key", "[scene]") {
    const std::string deep = "{\"description\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    CHECK_THAT(refusal(write("deep.json", deep)),
               Catch::Contains("description") && Catch::Contains("nested deeper than 32"));
    std::string objects;
    for (int i = 0; i < 40; ++i) objects += "{\"a\":";
    objects += "1" + std::string(40, '}');
    CHECK_THAT(refusal(write("objects.json", objects)), Catch::Contains("a.a.a"));
    std::string ok = "{\"geometry\": {\"tensor\": [1, 2, 3, 0, 0, 0]}, \"description\": " + std::string(20, '[') +
                     std::string(20, ']') + "}";
    CHECK(refusal(write("ok.json", ok)).empty());
}

TEST_CASE("read_scene_file: a key given twice is refused, naming it", "[scene]") {
    CHECK_THAT(refusal(write("dup.json", R"({"material": {"rho": 1430, "phi_deg": 30, "rho": -1}})")),
               Catch::EndsWith("material.rho is given twice: expected each key once"));
    CHECK_THAT(refusal(write("dup2.json", R"({"output": {}, "output": {}})")),
               Catch::Contains("output is given twice"));
    // the same name in two objects is not a duplicate
    CHECK(refusal(write("nodup.json", R"({"material": {"rho": 1}, "geometry": {"rho": 1}})")).empty());
}

TEST_CASE("read_scene_file: a number beyond the double range names the key and the file", "[scene]") {
    const std::string f = write("big.json", R"({"material": {"phi_deg": 30, "rho": 1e400}})");
    const std::string m = refusal(f);
    CHECK_THAT(m, Catch::StartsWith("--scene '" + f + "'"));
    CHECK_THAT(m, Catch::Contains("material.rho: 1e400 is out of range"));
    CHECK_THAT(refusal(write("bigl.json", R"({"geometry": {"tensor": [1, 2, -1e999]}})")),
               Catch::Contains("geometry.tensor[2]: -1e999 is out of range"));
}

TEST_CASE("scene values in messages are cut and escaped", "[scene]") {
    double rho = 1.0;
    sc::Schema s;
    s.command = "t";
    s.add(granvisc::rheology::number("rho", rho, "kg/m^3", "").range(0, 10));
    nlohmann::json file = {{"material", {{"rho", std::string(100000, 'x') + "\n"}}}};
    try {
        sc::resolve(s, file);
        FAIL("accepted");
    } catch (const sc::SceneError& e) {
        const std::string m = e.what();
        CHECK(m.size() < 200);
        CHECK(m.find('\n') == std::string::npos);
    }
}
