// The command's contract under mutated input: exit code 0 or 2, never a signal; on exit 2
// nothing on stdout, one error line on stderr and no file written; --dry-run prints nothing on
// stdout; --json prints one JSON document.
//
// Inputs: mutations of the example scenes (examples/scenes/*.json), of strain-rate tensor
// strings, and of the numeric (and a few path and name) flags of every subcommand, read from
// its own --scene-keys table. A fixed seed; cases that would start a computation longer than
// an element test run with --dry-run (every check, no computation). The cases run in-process
// (granvisc::app::run, the very function main() calls); every 100th also as a real process,
// where a signal or a write to the real stdout would show. corpus/*.json, every failure found,
// runs first: {"args": [...], "scene": "text of a scene file" (optional)}.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "entry.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Case {
    std::vector<std::string> args;  ///< after "granvisc"
    std::string scene;              ///< text of --scene FILE ("" none); FILE is added to args
    std::string origin;
};

struct Outcome {
    int code = -1;
    bool signalled = false;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// The scratch folders: work/ is the current folder of every case (empty before each).
struct Scratch {
    fs::path root = fs::temp_directory_path() / ("granvisc-fuzz-" + std::to_string(::getpid()));
    fs::path work = root / "work", scene = root / "scene.json", old = fs::current_path();
    Scratch() {
        fs::remove_all(root);
        fs::create_directories(work);
        fs::current_path(work);
    }
    ~Scratch() {
        fs::current_path(old);
        fs::remove_all(root);
    }
    void clear() const {
        for (const auto& e : fs::directory_iterator(work)) fs::remove_all(e.path());
    }
    bool work_empty() const { return fs::directory_iterator(work) == fs::directory_iterator(); }
};

std::vector<std::string> full_args(const Case& c, const Scratch& s) {
    std::vector<std::string> a = c.args;
    if (!c.scene.empty()) {
        std::ofstream(s.scene, std::ios::binary) << c.scene;
        a.push_back("--scene");
        a.push_back(s.scene.string());
    }
    return a;
}

Outcome run_in_process(const std::vector<std::string>& args) {
    std::vector<std::string> store = {"granvisc"};
    store.insert(store.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : store) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::ostringstream out, err;
    Outcome o;
    o.code = granvisc::app::run(static_cast<int>(store.size()), argv.data(), out, err);
    o.out = out.str();
    o.err = err.str();
    return o;
}

Outcome run_process(const std::vector<std::string>& args, const Scratch& s) {
    const fs::path out = s.root / "stdout", err = s.root / "stderr";
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int fi = ::open("/dev/null", O_RDONLY);
        ::dup2(fi, 0);
        ::dup2(fo, 1);
        ::dup2(fe, 2);
        std::vector<std::string> store = {GRANVISC_EXE};
        store.insert(store.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& a : store) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(GRANVISC_EXE, argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    Outcome o;
    o.signalled = WIFSIGNALED(status);
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.out = slurp(out);
    o.err = slurp(err);
    return o;
}

std::string show(const Case& c) {
    json j = {{"args", c.args}, {"origin", c.origin}};
    if (!c.scene.empty()) j["scene"] = c.scene;
    std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
    if (s.size() > 400) s = s.substr(0, 400) + "...";
    return s;
}

/// "" when the outcome keeps the contract, else what broke.
std::string contract(const Case& c, const std::vector<std::string>& args, const Outcome& o, const Scratch& s) {
    if (o.signalled) return "ended by a signal";
    if (o.code != 0 && o.code != 2) return "exit code " + std::to_string(o.code) + ": " + o.err.substr(0, 500);
    const bool dry = std::find(args.begin(), args.end(), "--dry-run") != args.end();
    const bool as_json = std::find(args.begin(), args.end(), "--json") != args.end();
    if (o.code == 2) {
        if (!o.out.empty()) return "exit 2 with output on stdout";
        if (!s.work_empty()) return "exit 2 with files written";
        int errors = 0, lines = 0;
        std::istringstream in(o.err);
        std::string line, last;
        while (std::getline(in, line)) {
            ++lines;
            errors += line.rfind("granvisc: error: ", 0) == 0;
            if (line.rfind("granvisc: ", 0) != 0) return "stderr line without 'granvisc: ': " + line.substr(0, 200);
            last = line;
        }
        if (errors != 1 || last.rfind("granvisc: error: ", 0) != 0)
            return "exit 2 without exactly one final error line";
        if (last.size() > 1500) return "an error line of " + std::to_string(last.size()) + " characters";
        return "";
    }
    if (dry && !o.out.empty()) return "--dry-run printed on stdout";
    if (as_json && !dry && !o.out.empty()) {
        try {
            const json doc = json::parse(o.out);
            if (doc.is_discarded()) return "--json output is not one JSON document";
        } catch (const std::exception& e) {
            return std::string("--json output is not one JSON document: ") + e.what();
        }
    }
    (void)c;
    return "";
}

/// A flag of a subcommand, from its --scene-keys table.
struct Flag {
    std::string flag, type;
    std::vector<std::string> choices;
};

std::vector<Flag> flags_of(const std::string& command) {
    const Outcome o = run_in_process({command, "--scene-keys"});
    std::vector<Flag> v;
    std::istringstream in(o.out);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cur;
        for (char ch : line) {
            if (ch == '|') {
                cells.push_back(cur);
                cur.clear();
            } else {
                cur += ch;
            }
        }
        if (cells.size() < 7) continue;
        auto trim = [](std::string t) {
            t.erase(0, t.find_first_not_of(" `"));
            t.erase(t.find_last_not_of(" `") + 1);
            return t;
        };
        Flag f{trim(cells[6]), trim(cells[2]), {}};
        if (f.flag.rfind("--", 0) != 0) continue;
        const std::string range = trim(cells[5]);
        if (f.type == "string" || f.type == "list of strings") {
            std::string item;
            std::istringstream r(range);
            while (std::getline(r, item, ',')) f.choices.push_back(trim(item));
        }
        v.push_back(f);
    }
    return v;
}

class Gen {
public:
    explicit Gen(std::uint64_t seed) : rng_(seed) {}
    std::size_t below(std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_) : 0; }
    bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    template <class T>
    const T& pick(const std::vector<T>& v) {
        return v[below(v.size())];
    }

    std::string number() {
        static const std::vector<std::string> special = {"0",
                                                         "-0",
                                                         "1",
                                                         "-1",
                                                         "2",
                                                         "3",
                                                         "0.5",
                                                         "2.5",
                                                         "1e400",
                                                         "-1e400",
                                                         "1e-400",
                                                         "1e-320",
                                                         "-1e-320",
                                                         "1e308",
                                                         "1.8e308",
                                                         "nan",
                                                         "inf",
                                                         "-inf",
                                                         "0x10",
                                                         "0X1p3",
                                                         "1/600",
                                                         "1/0",
                                                         "0/0",
                                                         "",
                                                         " ",
                                                         "1e",
                                                         "e1",
                                                         ".",
                                                         "+",
                                                         "9223372036854775807",
                                                         "9223372036854775808",
                                                         "1e19",
                                                         "-9e18",
                                                         "4294967296",
                                                         "1e300",
                                                         "1e-300",
                                                         "1\n2",
                                                         "1 2",
                                                         "1,2",
                                                         "\xd9\xa1",
                                                         "1e5",
                                                         "1000000",
                                                         "99999999999999999999",
                                                         "0.1e-5",
                                                         "3/4/5",
                                                         "1e+06",
                                                         std::string(400, '9'),
                                                         "--",
                                                         "-e5",
                                                         "1.0.0",
                                                         "\t5",
                                                         "5\r",
                                                         "true"};
        if (chance(0.45)) return pick(special);
        char b[64];
        const double mant = std::uniform_real_distribution<double>(1, 10)(rng_);
        const int ex = static_cast<int>(below(661)) - 330;
        std::snprintf(b, sizeof b, "%s%.*ge%d", chance(0.3) ? "-" : "", static_cast<int>(1 + below(17)), mant, ex);
        if (chance(0.3)) std::snprintf(b, sizeof b, "%s%zu", chance(0.2) ? "-" : "", below(2000));
        return b;
    }
    std::string list(bool numbers, const std::vector<std::string>& choices) {
        const std::size_t n = below(6);
        std::string s;
        for (std::size_t i = 0; i < n; ++i) {
            if (i) s += chance(0.8) ? "," : (chance(0.5) ? " " : ",,");
            s += numbers ? number() : name(choices);
        }
        return s;
    }
    std::string name(const std::vector<std::string>& choices) {
        static const std::vector<std::string> junk = {"",     "DP",   "x",    "auto",  "all",
                                                      "none", "dp\n", "\xff", "dp,mc", std::string(300, 'a')};
        return choices.empty() || chance(0.25) ? pick(junk) : pick(choices);
    }
    std::string path() {
        static const std::vector<std::string> p = {"",
                                                   ".",
                                                   "..",
                                                   "/",
                                                   "out",
                                                   "out/",
                                                   "out//",
                                                   "a/b",
                                                   "/nonexistent/x",
                                                   "/proc/x",
                                                   "/dev/null",
                                                   "/dev/full",
                                                   "x.svg",
                                                   "x.svg/",
                                                   "-",
                                                   "\n",
                                                   std::string(5000, 'p'),
                                                   "./y",
                                                   "/tmp",
                                                   "dir/.",
                                                   "\xff"};
        return pick(p);
    }
    std::string tensor() {
        const std::size_t n = chance(0.7) ? (chance(0.5) ? 6 : 9) : below(13);
        std::string s;
        for (std::size_t i = 0; i < n; ++i) {
            if (i) s += chance(0.9) ? " " : (chance(0.5) ? "," : "\n");
            s += chance(0.7) ? component() : number();
        }
        return s;
    }
    std::string component() {  // a finite number of any magnitude
        char b[64];
        const double mant = std::uniform_real_distribution<double>(-10, 10)(rng_);
        const int ex = static_cast<int>(below(617)) - 308;
        std::snprintf(b, sizeof b, "%.6ge%d", mant, chance(0.5) ? ex : static_cast<int>(below(7)) - 3);
        return chance(0.1) ? "0" : b;
    }

private:
    std::mt19937_64 rng_;
};

/// A random JSON value (for scene mutations): numbers, strings, lists, objects, nesting.
json random_value(Gen& g, int depth = 0) {
    switch (g.below(depth > 3 ? 5 : 7)) {
        case 0: return nullptr;
        case 1: return g.chance(0.5);
        case 2: return g.real(-1e3, 1e3);
        case 3: return static_cast<long long>(g.below(2000)) - 1000;
        case 4: return g.name({"dp", "mc", "mn", "auto", "cylinder", "ring", "constant", "mu_i"});
        case 5: {
            json a = json::array();
            for (std::size_t i = 0, n = g.below(8); i < n; ++i) a.push_back(random_value(g, depth + 1));
            return a;
        }
        default: {
            json o = json::object();
            for (std::size_t i = 0, n = g.below(4); i < n; ++i)
                o[g.name({"rho", "phi_deg", "x", "tensor"})] = random_value(g, depth + 1);
            return o;
        }
    }
}

std::string mutate_scene(Gen& g, const std::string& seed) {
    json j = json::parse(seed, nullptr, true, true);
    // structural: a leaf replaced, a key removed or added, a section retyped
    for (std::size_t k = 0, n = 1 + g.below(2); k < n; ++k) {
        std::vector<std::pair<std::string, std::string>> leaves;
        for (auto& [sec, v] : j.items())
            if (v.is_object())
                for (auto& [key, _] : v.items()) leaves.emplace_back(sec, key);
        if (leaves.empty()) break;
        const auto [sec, key] = g.pick(leaves);
        switch (g.below(5)) {
            case 0: j[sec].erase(key); break;
            case 1: j[sec][g.name({"rho", "cell", "tensor", "t_end", "nz"})] = random_value(g); break;
            case 2:
                j[g.chance(0.5)
                      ? sec
                      : std::string(g.name({"material", "effects", "numerics", "output", "geometry", "bogus"}))] =
                    random_value(g);
                break;
            default: j[sec][key] = random_value(g); break;
        }
    }
    std::string s = j.dump(g.chance(0.5) ? 2 : -1, ' ', false, json::error_handler_t::replace);
    // textual: a number token replaced by any number text, a key duplicated, bytes, nesting
    const std::size_t textual = g.below(4);
    for (std::size_t k = 0; k < textual; ++k) {
        switch (g.below(5)) {
            case 0: {  // a number token
                std::vector<std::size_t> starts;
                for (std::size_t i = 1; i < s.size(); ++i)
                    if ((std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-') &&
                        (s[i - 1] == ' ' || s[i - 1] == ':' || s[i - 1] == '[' || s[i - 1] == ','))
                        starts.push_back(i);
                if (starts.empty()) break;
                const std::size_t a = g.pick(starts);
                std::size_t b = a;
                while (b < s.size() && std::string("0123456789+-.eE").find(s[b]) != std::string::npos) ++b;
                std::string num = g.number();
                if (num.empty()) num = "0";
                s = s.substr(0, a) + num + s.substr(b);
                break;
            }
            case 1: {  // a key given twice
                const auto q = s.find(": {");
                if (q == std::string::npos) break;
                s.insert(q + 3,
                         "\"" + g.name({"rho", "phi_deg", "tensor", "cell", "yield_surface"}) + "\": 1, \"rho\": 2, ");
                break;
            }
            case 2: {  // bytes
                if (s.empty()) break;
                const std::size_t i = g.below(s.size());
                if (g.chance(0.5)) s[i] = static_cast<char>(g.below(256));
                else s.erase(i, 1 + g.below(8));
                break;
            }
            case 3: {  // nesting
                const std::size_t d = g.chance(0.5) ? 1 + g.below(40) : 1000 + g.below(100000);
                s.insert(s.find('{') + 1, "\"description\": " + std::string(d, '[') + std::string(d, ']') + ", ");
                break;
            }
            default:  // truncation
                s = s.substr(0, g.below(s.size() + 1));
                break;
        }
    }
    return s;
}

std::vector<Case> corpus() {
    std::vector<Case> v;
    const fs::path dir = fs::path(GRANVISC_SOURCE_DIR) / "tests/fuzz/corpus";
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        const json j = json::parse(slurp(f));
        Case c{j.at("args").get<std::vector<std::string>>(), j.value("scene", std::string()), f.filename().string()};
        v.push_back(c);
    }
    return v;
}

std::vector<Case> generate(std::size_t n_scene, std::size_t n_tensor, std::size_t n_flags) {
    Gen g(23);
    std::vector<Case> v;
    std::vector<std::pair<std::string, std::string>> seeds;  // command, text
    for (const auto& e : fs::directory_iterator(fs::path(GRANVISC_SOURCE_DIR) / "examples/scenes")) {
        const std::string text = slurp(e.path());
        seeds.emplace_back(json::parse(text, nullptr, true, true).at("command").get<std::string>(), text);
    }
    std::sort(seeds.begin(), seeds.end());
    for (std::size_t i = 0; i < n_scene; ++i) {
        const auto& [command, text] = seeds[i % seeds.size()];
        Case c{{command}, mutate_scene(g, text), "scene " + std::to_string(i)};
        // a computation longer than an element test is not started
        if (command != "element" || c.scene.find("lode_sweep") != std::string::npos || g.chance(0.3))
            c.args.push_back("--dry-run");
        if (g.chance(0.3)) c.args.push_back("--json");
        v.push_back(c);
    }
    for (std::size_t i = 0; i < n_tensor; ++i) {
        Case c{{"element", "--tensor", g.tensor()}, "", "tensor " + std::to_string(i)};
        if (g.chance(0.5)) c.args.push_back("--json");
        if (g.chance(0.3)) {
            c.args.push_back("--models");
            c.args.push_back(g.list(false, {"vm", "dp", "mc", "mn", "barodesy", "auto"}));
        }
        if (g.chance(0.3)) {
            c.args.push_back(g.pick(std::vector<std::string>{"--p", "--friction", "--phi", "--strain-rate-floor"}));
            c.args.push_back(c.args.back() == "--friction" ? g.name({"constant", "mu_i", "mu_i_regularised"})
                                                           : g.number());
        }
        v.push_back(c);
    }
    const std::map<std::string, std::vector<Flag>> flags = {
        {"element", flags_of("element")}, {"shallow", flags_of("shallow")}, {"collapse", flags_of("collapse")}};
    const std::vector<std::string> commands = {"element", "shallow", "collapse"};
    for (std::size_t i = 0; i < n_flags; ++i) {
        const std::string& command = commands[i % 3];
        Case c{{command}, "", "flags " + std::to_string(i)};
        bool dry = command != "element";
        if (command == "element") {
            const std::size_t base = g.below(4);
            if (base == 0) c.args.push_back("--table1");
            if (base == 1) {
                c.args.push_back("--tensor");
                c.args.push_back("-2 1 1 0 0 0");
            }
            if (base == 2) {
                c.args.push_back("--lode-sweep");
                c.args.push_back("7");
            }
        }
        if (command == "collapse" && g.chance(0.6)) c.args.push_back("--run");
        for (std::size_t k = 0, n = 1 + g.below(3); k < n; ++k) {
            const Flag& f = g.pick(flags.at(command));
            if (f.type == "boolean") {
                if (f.flag == "--run") continue;
                c.args.push_back(g.chance(0.8) ? f.flag
                                               : f.flag + "=" + g.name({"true", "false", "1", "0", "2", "yes"}));
                continue;
            }
            std::string value;
            if (f.type == "number" || f.type == "integer") value = g.number();
            else if (f.type == "list of numbers") value = g.list(true, {});
            else if (f.type == "list of strings") value = g.list(false, f.choices);
            else if (f.choices.empty()) value = g.path();  // --svg, --out, --openfoam
            else value = g.name(f.choices);
            if (f.flag == "--lode-sweep") dry = true;
            c.args.push_back(f.flag);
            c.args.push_back(value);
        }
        if (dry) c.args.push_back("--dry-run");
        if (g.chance(0.3)) c.args.push_back("--json");
        v.push_back(c);
    }
    return v;
}

/// Run every case; on a broken contract, the case as a corpus entry. Returns the failures.
std::vector<std::string> run_all(const std::vector<Case>& cases, std::size_t process_every, std::map<int, int>& codes) {
    const Scratch s;
    std::vector<std::string> failures;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const std::vector<std::string> args = full_args(c, s);
        s.clear();
        const Outcome o = run_in_process(args);
        ++codes[o.code];
        std::string broke = contract(c, args, o, s);
        if (broke.empty() && process_every && i % process_every == 0) {
            s.clear();
            const Outcome p = run_process(args, s);
            broke = contract(c, args, p, s);
            if (broke.empty() && (p.code != o.code || p.out != o.out))
                broke = "the process differs from the in-process run";
            if (!broke.empty()) broke = "as a process: " + broke;
        }
        if (!broke.empty()) failures.push_back(broke + "\n  case: " + show(c));
        if (failures.size() >= 20) break;
    }
    s.clear();
    return failures;
}

}  // namespace

TEST_CASE("fuzz: the regression corpus keeps the contract", "[fuzz]") {
    const std::vector<Case> cases = corpus();
    REQUIRE(cases.size() >= 20);
    std::map<int, int> codes;
    const auto failures = run_all(cases, 1, codes);  // every corpus case also as a process
    for (const auto& f : failures) FAIL_CHECK(f);
    CHECK(codes[2] >= 15);
}

TEST_CASE("fuzz: 12,000 mutated scenes, tensors and flags keep the contract (seed 23)", "[fuzz]") {
    const std::vector<Case> cases = generate(4500, 3000, 4500);
    REQUIRE(cases.size() == 12000);
    std::map<int, int> codes;
    const auto failures = run_all(cases, 100, codes);
    for (const auto& f : failures) FAIL_CHECK(f);
    // both outcomes are exercised in earnest: neither all refused nor all accepted
    INFO("exit 0: " << codes[0] << ", exit 2: " << codes[2]);
    CHECK(codes[0] > 1000);
    CHECK(codes[2] > 1000);
    WARN("fuzz: " << cases.size() << " cases, exit 0: " << codes[0] << ", exit 2: " << codes[2]);
}
