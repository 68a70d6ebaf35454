// io: tables of numbers (table.hpp). What table_bytes writes, read_table reads back with the
// same names and values, in each format (CSV and .npy bit for bit: every number as its shortest
// round-trip text); the format is recognised from the first bytes; a bad row is reported with its row and
// line and leaves NaN in its place while the other rows are read; a C-order .npy is read in
// place.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/io/npy.hpp"
#include "granvisc/io/table.hpp"

namespace io = granvisc::io;
using io::TableFormat;

namespace {
const std::vector<std::string> names = {"a", "b", "c"};

/// Values whose shortest text is long or unusual: 0.1, 1/3, subnormal, huge, signed zero.
std::vector<double> values() {
    return {0.1,
            1.0 / 3.0,
            std::numeric_limits<double>::denorm_min(),
            -1.7976931348623157e308,
            -0.0,
            1e-5,
            2.5,
            -7.0,
            6.02214076e23,
            0.0,
            1.0,
            -1e-300};
}

bool same_bits(const double* a, const double* b, std::size_t n) {
    return n == 0 || std::memcmp(a, b, n * sizeof(double)) == 0;
}
}  // namespace

TEST_CASE("table: what is written in each format reads back with its names and every value's bits", "[io][table]") {
    const std::vector<double> v = values();
    for (const TableFormat f : {TableFormat::csv, TableFormat::jsonl, TableFormat::npy}) {
        INFO(io::to_string(f));
        const std::string bytes = io::table_bytes(f, names, 4, v.data());
        CHECK(io::sniff_table_format(bytes) == f);
        const io::Table t = io::read_table(bytes, "t", {3}, names);
        CHECK(t.format == f);
        CHECK(t.width == 3);
        REQUIRE(t.rows == 4);
        CHECK(t.bad.empty());
        if (f == TableFormat::jsonl) {  // JSON reads "-0" as the integer 0: equal, not the same bits
            for (std::size_t i = 0; i < v.size(); ++i) CHECK(t.values[i] == v[i]);
        } else {
            CHECK(same_bits(t.values, v.data(), v.size()));
        }
        if (f != TableFormat::jsonl) CHECK(t.header == names);  // JSON lines name the values in each row
    }
}

TEST_CASE("table: the header and the rows written in parts are the whole table", "[io][table]") {
    const std::vector<double> v = values();
    for (const TableFormat f : {TableFormat::csv, TableFormat::jsonl, TableFormat::npy}) {
        INFO(io::to_string(f));
        std::string parts = io::table_header_bytes(f, names, 4);
        io::append_table_rows(f, names, 1, v.data(), parts);
        io::append_table_rows(f, names, 3, v.data() + 3, parts);
        CHECK(parts == io::table_bytes(f, names, 4, v.data()));
    }
}

TEST_CASE("table: CSV and JSON lines are the documented text, non-finite values null in JSON", "[io][table]") {
    const double row[3] = {0.1, std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()};
    CHECK(io::table_bytes(TableFormat::csv, names, 1, row) == "a,b,c\n0.1,nan,-inf\n");
    CHECK(io::table_bytes(TableFormat::jsonl, names, 1, row) == "{\"a\":0.1,\"b\":null,\"c\":null}\n");
    const io::Table t = io::read_table(std::string_view("a,b,c\n0.1,nan,-inf\n"), "t", {3}, {});
    REQUIRE(t.rows == 1);
    CHECK(t.values[0] == 0.1);
    CHECK(std::isnan(t.values[1]));
    CHECK(t.values[2] == -std::numeric_limits<double>::infinity());
}

TEST_CASE("table: the format is recognised from the first bytes", "[io][table]") {
    CHECK(io::sniff_table_format(std::string_view("\x93NUMPY\x01\x00", 8)) == TableFormat::npy);
    CHECK(io::sniff_table_format("  \n[1, 2]") == TableFormat::jsonl);
    CHECK(io::sniff_table_format("{\"D\": [1]}") == TableFormat::jsonl);
    CHECK(io::sniff_table_format("1,2,3") == TableFormat::csv);
    CHECK(io::sniff_table_format("# comment\n[1]") == TableFormat::csv);
    CHECK(io::sniff_table_format("") == TableFormat::csv);
}

TEST_CASE("table: a bad CSV row is reported with its row and line, NaN in its place, the others read", "[io][table]") {
    const std::string_view text =
        "# a comment\n"
        "x,y\n"        // line 2: the header
        "1,2\n"        // row 0
        "\n"           // blank: skipped
        "3,abc\n"      // row 1: not a number
        " +4 , 5\r\n"  // row 2: spaces, '+', CR
        "6,7,8\n"      // row 3: three values
        "Inf,-nan\n";  // row 4
    const io::Table t = io::read_table(text, "t.csv", {2, 3}, {});
    CHECK(t.header == std::vector<std::string>{"x", "y"});
    CHECK(t.width == 2);
    REQUIRE(t.rows == 5);
    CHECK(t.line == std::vector<std::size_t>{3, 5, 6, 7, 8});
    REQUIRE(t.bad.size() == 2);
    CHECK(t.bad[0].row == 1);
    CHECK(t.bad[0].line == 5);
    CHECK(t.bad[0].error == "'abc' is not a number");
    CHECK(t.bad[1].row == 3);
    CHECK(t.bad[1].line == 7);
    CHECK(t.bad[1].error == "3 values: expected 2");
    CHECK(t.values[0] == 1);
    CHECK(t.values[1] == 2);
    CHECK(std::isnan(t.values[2]));
    CHECK(std::isnan(t.values[3]));
    CHECK(t.values[4] == 4);
    CHECK(t.values[5] == 5);
    CHECK(std::isnan(t.values[6]));
    CHECK(std::isnan(t.values[7]));
    CHECK(t.values[8] == std::numeric_limits<double>::infinity());
    CHECK(std::isnan(t.values[9]));
}

TEST_CASE("table: without a header the first good row of an allowed width sets the width", "[io][table]") {
    const io::Table t = io::read_table(std::string_view("1,2,3,4\n5,6,7\n8,9,10\n"), "t", {3, 6}, {});
    CHECK(t.header.empty());
    CHECK(t.width == 3);
    REQUIRE(t.rows == 3);
    REQUIRE(t.bad.size() == 1);
    CHECK(t.bad[0].row == 0);
    CHECK(t.bad[0].error == "4 values: expected 3");
    const io::Table none = io::read_table(std::string_view("1,2\n"), "t", {3, 6}, {});
    CHECK(none.width == 0);
    REQUIRE(none.bad.size() == 1);
    CHECK(none.bad[0].error == "2 values: expected 3 or 6");
}

TEST_CASE("table: JSON lines rows are arrays or objects read through the keys, in the keys' order", "[io][table]") {
    const std::string_view text =
        "{\"p\": 2, \"D\": [1, 0, 0, 0, 0, 0]}\n"
        "[1, 2, 3, 4, 5, 6, null]\n"
        "{\"D\": [1, 0, 0, 0, 0, 0], \"q\": 1}\n"
        "[1, \"x\", 3, 4, 5, 6, 7]\n"
        "not json\n"
        "42\n";
    const io::Table t = io::read_table(text, "t.jsonl", {7}, {"D", "p"});
    CHECK(t.format == TableFormat::jsonl);
    CHECK(t.width == 7);
    REQUIRE(t.rows == 6);
    CHECK(t.values[0] == 1);
    CHECK(t.values[6] == 2);  // p after D, as the keys say
    CHECK(std::isnan(t.values[13]));
    REQUIRE(t.bad.size() == 4);
    CHECK(t.bad[0].row == 2);
    CHECK(t.bad[0].error == "unknown key \"q\" (expected \"D\", \"p\")");
    CHECK(t.bad[1].error == "\"x\" is not a number");
    CHECK(t.bad[2].error == "not a JSON value");
    CHECK(t.bad[3].error == "expected an array of numbers or an object");
    CHECK(t.bad[3].line == 6);
}

TEST_CASE("table: a C-order .npy is read in place, a Fortran-order one in C order, a wrong shape refused",
          "[io][table]") {
    const std::vector<double> v = values();
    const std::string c = io::npy_bytes({4, 3}, v.data());
    const io::Table t = io::read_table(std::string_view(c), "t.npy", {3}, {});
    CHECK(t.values == reinterpret_cast<const double*>(c.data() + io::parse_npy_header(c, "t.npy").data_offset));
    CHECK(t.storage.empty());
    CHECK(t.line.empty());
    CHECK(t.rows == 4);

    std::string f = c;  // the same bytes, declared column after column (Fortran order)
    const std::string from = "'fortran_order': False", to = "'fortran_order': True, ";
    f.replace(f.find(from), from.size() + 1, to);  // one space of the padding taken, the length kept
    REQUIRE(f.size() == c.size());
    const io::Table ft = io::read_table(std::string_view(f), "f.npy", {3}, {});
    REQUIRE(ft.rows == 4);
    CHECK(ft.values[1] == v[4]);  // C element (0, 1) is the second column's first value
    CHECK(ft.values[3] == v[1]);

    CHECK_THROWS_WITH(io::read_table(std::string_view(c), "t.npy", {6}, {}),
                      "t.npy: .npy rows of 3 values: expected 6");
    const std::string cube = io::npy_bytes({2, 2, 3}, v.data());
    CHECK_THROWS_WITH(io::read_table(std::string_view(cube), "t.npy", {3, 6}, {}),
                      "t.npy: .npy shape (2, 2, 3): expected (n, 3 or 6)");
}
