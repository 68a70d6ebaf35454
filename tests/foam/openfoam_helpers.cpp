// granvisc foam tests: running OpenFOAM and reading its ascii files (see openfoam_helpers.hpp).
#include "openfoam_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace granvisc::foam::test {

fs::path work_dir() { return fs::path(GRANVISC_FOAM_TEST_DIR); }
fs::path plugin_library_path() { return work_dir() / "lib" / "libgranularViscosity.so"; }

fs::path openfoam_cache() {
    const char* c = std::getenv("GRANVISC_OPENFOAM_CACHE");
    return c && *c ? fs::path(c) : fs::path("/opt/granvisc-openfoam");
}

namespace {
void set_environment() {
    if (!std::getenv("WM_PROJECT_DIR")) setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 1);
    setenv("FOAM_SIGFPE", "true", 1);
}
bool on_path(const std::string& tool) { return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0; }
}  // namespace

std::string openfoam_missing() {
    set_environment();
    std::string missing;
    for (const char* tool : {"blockMesh", "checkMesh", "setFields", "interFoam", "multiphaseInterFoam",
                             "foamDictionary", "postProcess", "decomposePar"})
        if (!on_path(tool)) missing += std::string(" ") + tool;
    if (!missing.empty())
        return "OpenFOAM tools not found on PATH:" + missing +
               ". Run tests/foam/install-openfoam.sh (as root) to install Debian's OpenFOAM v1912.";
    if (!fs::exists(openfoam_cache() / ".complete") || !fs::exists(openfoam_cache() / "wmake-env.sh"))
        return "the wmake chain for the plug-in is missing in " + openfoam_cache().string() +
               ". Run tests/foam/install-openfoam.sh (as root).";
    return {};
}

void require_openfoam() {
    const std::string missing = openfoam_missing();
    if (!missing.empty()) FAIL(missing);
    if (!fs::exists(plugin_library_path()))
        FAIL("the plug-in library " + plugin_library_path().string() +
             " is missing: the wmake test (foam: the plug-in ... compiles with wmake) must run first");
}

int run(const fs::path& dir, const std::string& command, const std::string& log) {
    set_environment();
    const std::string cmd = "cd '" + dir.string() + "' && ( " + command + " ) > '" + log + "' 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

namespace {

// Read `count` numbers from text at pos, skipping parentheses and white space.
std::vector<double> read_numbers(const std::string& t, std::size_t pos, std::size_t count, const fs::path& file) {
    std::vector<double> out;
    out.reserve(count);
    const char* p = t.c_str() + pos;
    const char* end = t.c_str() + t.size();
    while (out.size() < count && p < end) {
        if (std::isspace(static_cast<unsigned char>(*p)) || *p == '(' || *p == ')') {
            ++p;
            continue;
        }
        char* q = nullptr;
        const double v = std::strtod(p, &q);
        if (q == p)
            throw std::runtime_error("unexpected text in " + file.string() +
                                     " near: " + std::string(p, std::min<std::size_t>(40, end - p)));
        out.push_back(v);
        p = q;
    }
    if (out.size() != count) throw std::runtime_error("too few values in " + file.string());
    return out;
}

// After the FoamFile header: the position of the list's size N.
std::size_t after_header(const std::string& t) {
    std::size_t h = t.find("FoamFile");
    h = t.find('}', h);
    // skip comment lines
    std::size_t p = h + 1;
    while (p < t.size()) {
        while (p < t.size() && std::isspace(static_cast<unsigned char>(t[p]))) ++p;
        if (t.compare(p, 2, "//") == 0) {
            p = t.find('\n', p);
            continue;
        }
        break;
    }
    return p;
}

}  // namespace

std::vector<double> read_internal_field(const fs::path& file, int ncomp, std::size_t n_cells) {
    const std::string t = read_text(file);
    std::size_t p = t.find("internalField");
    if (p == std::string::npos) throw std::runtime_error("no internalField in " + file.string());
    p += 13;
    while (std::isspace(static_cast<unsigned char>(t[p]))) ++p;
    if (t.compare(p, 7, "uniform") == 0) {
        const std::vector<double> v = read_numbers(t, p + 7, static_cast<std::size_t>(ncomp), file);
        std::vector<double> out;
        for (std::size_t i = 0; i < std::max<std::size_t>(n_cells, 1); ++i) out.insert(out.end(), v.begin(), v.end());
        return out;
    }
    if (t.compare(p, 10, "nonuniform") != 0) throw std::runtime_error("cannot read internalField of " + file.string());
    p = t.find('>', p) + 1;  // List<type>
    char* q = nullptr;
    const long n = std::strtol(t.c_str() + p, &q, 10);
    return read_numbers(t, static_cast<std::size_t>(q - t.c_str()), static_cast<std::size_t>(n) * ncomp, file);
}

std::vector<double> read_list_file(const fs::path& file, int ncomp) {
    const std::string t = read_text(file);
    const std::size_t p = after_header(t);
    char* q = nullptr;
    const long n = std::strtol(t.c_str() + p, &q, 10);
    return read_numbers(t, static_cast<std::size_t>(q - t.c_str()), static_cast<std::size_t>(n) * ncomp, file);
}

std::vector<fs::path> time_dirs(const fs::path& case_dir) {
    std::vector<std::pair<double, fs::path>> found;
    for (const auto& e : fs::directory_iterator(case_dir)) {
        if (!e.is_directory()) continue;
        const std::string name = e.path().filename().string();
        char* q = nullptr;
        const double t = std::strtod(name.c_str(), &q);
        if (q == name.c_str() || *q != '\0' || t == 0.0) continue;
        found.emplace_back(t, e.path());
    }
    std::sort(found.begin(), found.end());
    std::vector<fs::path> out;
    for (auto& f : found) out.push_back(f.second);
    return out;
}

}  // namespace granvisc::foam::test
