// granvisc element --batch from the outside: the same numbers as element --tensor for every
// row, in CSV, JSON lines and .npy; bad rows reported by kind and number while the others are computed;
// --strict stops; the .npy result read back field by field.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "../rheology/random_tensors.hpp"
#include "granvisc/io/npy.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/io/table.hpp"
#include "run_cli.hpp"

using granvisc::test::run_cli;
using granvisc::test::slurp;
using nlohmann::json;
namespace fs = std::filesystem;
namespace io = granvisc::io;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("granvisc-batch-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

void write(const fs::path& p, const std::string& bytes) {
    std::ofstream f(p, std::ios::binary);
    f << bytes;
}

/// Agreement to 1e-13 relative (both infinite or both NaN count as equal).
bool close(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    if (std::isinf(a) || std::isinf(b)) return a == b;
    return std::fabs(a - b) <= 1e-13 * std::fmax(std::fabs(a), std::fabs(b));
}

/// A JSON value of `element --tensor --json` as a double (null: NaN or, for eta, +inf at rest).
double num(const json& j, bool null_is_inf = false) {
    return j.is_null() ? (null_is_inf ? INFINITY : NAN) : j.get<double>();
}

/// Rows Dxx..Dyz p: random tensors of several magnitudes, the exact Table 1 directions, at rest,
/// and p = 0.
std::vector<std::vector<double>> sample_rows(int n) {
    std::mt19937_64 g(21);
    std::uniform_real_distribution<double> lg(-3, 3);
    std::vector<std::vector<double>> rows;
    const double s = 1 / std::sqrt(3.0);
    rows.push_back({-2 * s, s, s, 0, 0, 0, 1000});
    rows.push_back({-1, 0, 1, 0, 0, 0, 1000});
    rows.push_back({2 * s, -s, -s, 0, 0, 0, 1000});
    rows.push_back({0, 0, 0, 0, 0, 0, 5});
    rows.push_back({-1, 0, 1, 0, 0.3, 0, 0});
    rows.push_back({-1.155, 0.577, 0.577, 0, 0, 0, 2});  // a trace
    while (static_cast<int>(rows.size()) < n) {
        const auto d = granvisc::test::random_deviatoric(g);
        const double m = std::pow(10.0, lg(g));
        rows.push_back({m * d.xx, m * d.yy, m * d.zz, m * d.xy, m * d.xz, m * d.yz, std::pow(10.0, lg(g) + 2)});
    }
    return rows;
}

std::string csv_of(const std::vector<std::vector<double>>& rows) {
    std::string s = "Dxx,Dyy,Dzz,Dxy,Dxz,Dyz,p\n";
    for (const auto& r : rows) {
        for (std::size_t k = 0; k < r.size(); ++k) {  // appended: g++ 12 warns falsely (-Wrestrict) on "," + string
            if (k) s += ',';
            s += io::shortest(r[k]);
        }
        s += '\n';
    }
    return s;
}

}  // namespace

TEST_CASE("element --batch: every row as element --tensor gives it, to 1e-13", "[cli][batch]") {
    const auto rows = sample_rows(24);
    const fs::path in = scratch("rows.csv");
    write(in, csv_of(rows));
    const auto r = run_cli("element --batch '" + in.string() + "' --models dp,mc,mn,vm");
    INFO(r.err);
    REQUIRE(r.code == 0);
    const io::Table out = io::read_table(r.out, "stdout", {1 + 4 * 4}, {});
    REQUIRE(out.rows == rows.size());
    REQUIRE(out.header.front() == "theta_deg");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        std::string tensor;
        for (std::size_t k = 0; k < 6; ++k) {
            if (k) tensor += ' ';
            tensor += io::shortest(rows[i][k]);
        }
        const auto e = run_cli("element --tensor \"" + tensor + "\" --p " + io::shortest(rows[i][6]) +
                               " --models dp,mc,mn,vm --json");
        const double* got = out.values + i * out.width;
        INFO("row " << i + 1 << ": " << tensor << " p = " << rows[i][6]);
        if (rows[i][6] == 0) {  // von Mises with tau_y = sin(phi) p = 0: refused by both
            CHECK(e.code == 2);
            CHECK_THAT(r.err, Catch::Contains("row " + std::to_string(i + 1) + " (line " + std::to_string(i + 2) +
                                              "): von Mises"));
            for (std::size_t c = 0; c < out.width; ++c) CHECK(std::isnan(got[c]));
            continue;
        }
        REQUIRE(e.code == 0);
        const json doc = json::parse(e.out);
        CHECK(close(got[0], doc["tensor"]["lode_angle_deg"].get<double>()));
        for (std::size_t m = 0; m < 4; ++m) {
            const json& res = doc["results"][m];
            INFO(res["model"]);
            CHECK(out.header[1 + 4 * m] == "eta_" + res["model"].get<std::string>());
            CHECK(close(got[1 + 4 * m], num(res["eta"], true)));
            CHECK(close(got[2 + 4 * m], num(res["nu"])));
            CHECK(close(got[3 + 4 * m], num(res["tdev_norm_over_p"])));
            CHECK(close(got[4 + 4 * m], num(res["tdev_relative_to_dp"])));
        }
    }
    CHECK_THAT(r.err, Catch::Contains("have a trace") && Catch::Contains("row 6"));
}

TEST_CASE("element --batch: CSV, JSON lines and .npy give the same numbers, in their own format", "[cli][batch]") {
    const auto rows = sample_rows(200);
    const fs::path csv = scratch("same.csv"), jl = scratch("same.jsonl"), npy = scratch("same.npy"),
                   res = scratch("same-out.npy");
    write(csv, csv_of(rows));
    std::string jsonl;
    std::vector<double> flat;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        if (i % 2 == 0) jsonl += json({r[0], r[1], r[2], r[3], r[4], r[5], r[6]}).dump() + "\n";
        else jsonl += json({{"D", {r[0], r[1], r[2], r[3], r[4], r[5]}}, {"p", r[6]}}).dump() + "\n";
        flat.insert(flat.end(), r.begin(), r.end());
    }
    write(jl, jsonl);
    write(npy, io::npy_bytes({rows.size(), 7}, flat.data()));
    const auto a = run_cli("element --batch '" + csv.string() + "'");
    const auto b = run_cli("element --batch -", jl.string());
    const auto c = run_cli("element --batch '" + npy.string() + "' --out '" + res.string() + "' --json");
    REQUIRE(a.code == 0);
    REQUIRE(b.code == 0);
    REQUIRE(c.code == 0);
    CHECK_THAT(b.out, Catch::StartsWith("{\"theta_deg\":"));
    const json summary = json::parse(c.out);
    CHECK(summary["rows"] == rows.size());
    CHECK(summary["format"] == "npy");
    CHECK(summary["bad_rows"].empty());
    CHECK(summary["columns"][1]["unit"] == "Pa s");
    const std::string res_bytes = slurp(res);  // the .npy table points into it
    const io::Table ta = io::read_table(a.out, "csv", {13}, {});
    const io::Table tb = io::read_table(b.out, "jsonl", {13}, ta.header),
                    tc = io::read_table(res_bytes, "npy", {13}, {});
    REQUIRE(tc.format == io::TableFormat::npy);
    REQUIRE(tc.header == ta.header);
    REQUIRE(tb.rows == rows.size());
    REQUIRE(tb.width == 13);
    REQUIRE(tc.rows == rows.size());
    for (std::size_t i = 0; i < ta.rows * ta.width; ++i) {
        CHECK((std::isnan(tc.values[i]) ? std::isnan(ta.values[i])
                                        : ta.values[i] == tc.values[i]));  // exact: shortest round trip
        const double j = tb.values[i];                                     // JSON lines: null for the non-finite ones
        CHECK((std::isfinite(tc.values[i]) ? j == tc.values[i] : std::isnan(j)));
    }
}

TEST_CASE("element --batch: bad rows reported by kind and number, the others computed, --strict stops",
          "[cli][batch]") {
    const fs::path in = scratch("bad.csv"), out = scratch("bad-out.csv");
    write(in,
          "# strain rates\nDxx,Dyy,Dzz,Dxy,Dxz,Dyz\n-1,0,1,0,0,0\n1,2,nan,0,0,0\n1,2\n\n-1,0,1,0,x,0\n-2,1,1,0,0,0\n");
    auto r = run_cli("element --batch '" + in.string() + "' --models mn");
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.err, Catch::Contains("row 2 (line 4): Dzz = nan"));
    CHECK_THAT(r.err, Catch::Contains("2 unreadable rows (row 3 (line 5), row 4 (line 7)): their results are NaN; "
                                      "the first: 2 values: expected 6"));
    CHECK(granvisc::test::line_count(r.err) == 2);  // one warning per kind of bad row
    const io::Table t = io::read_table(r.out, "stdout", {5}, {});
    REQUIRE(t.rows == 5);
    CHECK(std::isfinite(t.values[0 * 5 + 1]));
    for (std::size_t i : {1u, 2u, 3u})
        for (std::size_t c = 0; c < 5; ++c) CHECK(std::isnan(t.values[i * 5 + c]));
    CHECK(std::fabs(t.values[4 * 5] + 30) < 1e-9);  // TXC
    r = run_cli("element --batch '" + in.string() + "' --strict --out '" + out.string() + "'");
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(granvisc::test::line_count(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("row 2 (line 4)") && Catch::Contains("--strict"));
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("element --batch: input errors are one line and exit 2", "[cli][batch]") {
    const fs::path hdr = scratch("hdr.csv"), f4 = scratch("f4.npy"), ok = scratch("ok.csv");
    write(hdr, "Dxx,Dyy,Dzz,Dxz,Dxy,Dyz\n1,0,-1,0,0,0\n");
    std::string npy = io::npy_bytes({1, 6}, std::vector<double>(6, 0.0).data());
    npy.replace(npy.find("<f8"), 3, "<f4");
    write(f4, npy);
    write(ok, "-1,0,1,0,0,0\n");
    struct Case {
        std::string args, names;
    };
    const Case cases[] = {
        {"element --batch '" + hdr.string() + "'", "expected 'Dxx,Dyy,Dzz,Dxy,Dxz,Dyz'"},
        {"element --batch '" + f4.string() + "'", "'<f4': expected float64"},
        {"element --batch /nonexistent/x.csv", "cannot read '/nonexistent/x.csv'"},
        {"element --batch '" + ok.string() + "' --models barodesy", "barodesy is not a viscosity"},
        {"element --batch '" + ok.string() + "' --models auto", "auto chooses per tensor"},
        {"element --batch '" + ok.string() + "' --json", "give --out FILE"},
        {"element --batch '" + ok.string() + "' --tensor \"1 0 -1 0 0 0\"", "exclusive"},
        {"element --table1 --out x.csv", "output.out: only with geometry.batch"},
    };
    for (const auto& c : cases) {
        const auto r = run_cli(c.args);
        INFO(c.args << "\nstderr: " << r.err);
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        CHECK(granvisc::test::line_count(r.err) == 1);
        CHECK_THAT(r.err, Catch::Contains(c.names));
    }
}

TEST_CASE(".npy: plain and structured arrays round-trip, Fortran order is read as C order", "[io][npy]") {
    const std::vector<double> v = {1, 2, 3, 4, 5, 6};
    io::NpyArray a = io::parse_npy(io::npy_bytes({2, 3}, v.data()), "t");
    CHECK(a.shape == std::vector<std::size_t>{2, 3});
    CHECK(a.data == v);
    const std::string plain = io::npy_bytes({2, 3}, v.data());
    CHECK((plain.find('\n') + 1) % 64 == 0);  // the header is padded to a multiple of 64 bytes
    a = io::parse_npy(io::npy_structured_bytes(3, {"a", "b"}, v.data()), "t");
    CHECK(a.fields == std::vector<std::string>{"a", "b"});
    CHECK(a.shape == std::vector<std::size_t>{3, 2});
    CHECK(a.data == v);
    std::string f = plain;
    f.replace(f.find("False"), 5, "True ");
    a = io::parse_npy(f, "t");  // the same bytes read column after column
    CHECK(a.data == std::vector<double>{1, 3, 5, 2, 4, 6});
    CHECK_THROWS_WITH(io::parse_npy(plain.substr(0, plain.size() - 8), "t"), Catch::Contains("truncated"));
    CHECK_THROWS_WITH(io::parse_npy("hello world", "t"), Catch::Contains("not a NumPy .npy file"));
}
