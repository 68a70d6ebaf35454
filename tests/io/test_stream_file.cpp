// io: large inputs and outputs (stream_file.hpp). An OutputStream writes under a temporary name
// beside its target and puts the file in place only on commit(), replacing what was there; a
// stream abandoned before commit() (an error on the way), or whose rename fails, leaves no file
// behind and the target as it was. InputBytes gives a file's bytes exactly, an empty file as
// none, and refuses what it cannot read naming the path.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/io/stream_file.hpp"

namespace fs = std::filesystem;
namespace io = granvisc::io;

namespace {
/// A fresh empty folder for one test, removed with it.
struct Scratch {
    fs::path dir;
    explicit Scratch(const std::string& name) {
        dir = fs::temp_directory_path() / ("granvisc-stream-" + name + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    /// The names in the folder, sorted.
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
}  // namespace

TEST_CASE("stream_file: the output appears only on commit, under a temporary name until then", "[io][stream]") {
    Scratch s("commit");
    const fs::path target = s.dir / "out.csv";
    {
        io::OutputStream out(target);
        out.write("a,b\n");
        out.write(std::string("1,\0002\n", 5));
        CHECK_FALSE(fs::exists(target));
        const std::vector<std::string> before = s.names();
        REQUIRE(before.size() == 1);
        CHECK(before[0].rfind(".out.csv.tmp-" + std::to_string(::getpid()) + "-", 0) == 0);  // beside it, hidden
        out.commit();
    }
    CHECK(s.names() == std::vector<std::string>{"out.csv"});
    CHECK(slurp(target) == std::string("a,b\n1,\0002\n", 9));
}

TEST_CASE("stream_file: commit replaces an existing file, which stays whole until then", "[io][stream]") {
    Scratch s("replace");
    const fs::path target = s.dir / "out.csv";
    spit(target, "old\n");
    {
        io::OutputStream out(target);
        out.write("new\n");
        CHECK(slurp(target) == "old\n");
        out.commit();
    }
    CHECK(slurp(target) == "new\n");
    CHECK(s.names() == std::vector<std::string>{"out.csv"});
}

TEST_CASE("stream_file: a stream abandoned before commit leaves no file and the target as it was", "[io][stream]") {
    Scratch s("abandon");
    const fs::path fresh = s.dir / "fresh.npy", kept = s.dir / "kept.npy";
    spit(kept, "before");
    try {
        io::OutputStream a(fresh), b(kept);
        a.write(std::string(1 << 20, 'x'));
        b.write("half");
        throw std::runtime_error("an error on the way");
    } catch (const std::runtime_error&) {
    }
    CHECK(s.names() == std::vector<std::string>{"kept.npy"});
    CHECK(slurp(kept) == "before");
}

TEST_CASE("stream_file: a failed rename throws naming the target and leaves no temporary file", "[io][stream]") {
    Scratch s("rename");
    const fs::path target = s.dir / "taken";
    fs::create_directories(target / "inside");  // a non-empty folder: a file cannot replace it
    {
        io::OutputStream out(target);
        out.write("data");
        CHECK_THROWS_WITH(out.commit(), Catch::StartsWith("cannot rename into " + target.string() + ": "));
    }
    CHECK(s.names() == std::vector<std::string>{"taken"});
    CHECK(fs::is_directory(target / "inside"));
}

TEST_CASE("stream_file: an output in a folder that does not exist is refused before anything is written",
          "[io][stream]") {
    Scratch s("nofolder");
    const fs::path target = s.dir / "missing" / "out.csv";
    CHECK_THROWS_WITH(io::OutputStream(target), "cannot write " + target.string() + ": folder " +
                                                    (s.dir / "missing").string() + " does not exist");
    CHECK(s.names().empty());
}

TEST_CASE("stream_file: two streams to one target get different temporary names", "[io][stream]") {
    Scratch s("two");
    const fs::path target = s.dir / "out";
    io::OutputStream a(target), b(target);
    CHECK(s.names().size() == 2);
    a.write("a");
    b.write("b");
    a.commit();
    b.commit();  // the last commit wins
    CHECK(slurp(target) == "b");
    CHECK(s.names() == std::vector<std::string>{"out"});
}

TEST_CASE("stream_file: InputBytes gives a file's bytes exactly, and refuses what it cannot read", "[io][stream]") {
    Scratch s("input");
    std::string bytes(70000, '\0');  // more than one read chunk, with NUL bytes
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 31 % 251);
    spit(s.dir / "in.bin", bytes);
    {
        const io::InputBytes in((s.dir / "in.bin").string());
        CHECK(in.size() == bytes.size());
        CHECK(in.view() == bytes);
    }
    spit(s.dir / "empty", "");
    {
        const io::InputBytes in((s.dir / "empty").string());
        CHECK(in.size() == 0);
        CHECK(in.view().empty());
    }
    const std::string missing = (s.dir / "missing").string();
    CHECK_THROWS_AS(io::InputBytes(missing), std::invalid_argument);
    CHECK_THROWS_WITH(io::InputBytes(missing), "cannot read '" + missing + "': No such file or directory");
    CHECK_THROWS_WITH(io::InputBytes(s.dir.string()), "cannot read '" + s.dir.string() + "': Is a directory");
}
