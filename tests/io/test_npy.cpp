// io: .npy files (npy.hpp). What is written reads back with the same shape, field names and
// values bit for bit; the header is what numpy.load expects (magic, version 1.0, a dict padded
// to a multiple of 64 bytes ending in '\n'); Fortran-order arrays are read in C order; and every
// malformed input is refused with one line naming the input, never read past its end.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/io/npy.hpp"

namespace io = granvisc::io;

namespace {
/// Values whose bits a text round trip would lose or change: signed zero, subnormals, the
/// extremes, infinities and a NaN with a payload.
std::vector<double> awkward_values(std::size_t n) {
    std::vector<double> v;
    std::uint64_t nan_bits = 0x7ff8000000000abcULL;
    double payload_nan = 0;
    std::memcpy(&payload_nan, &nan_bits, sizeof payload_nan);
    const double special[] = {-0.0,
                              std::numeric_limits<double>::denorm_min(),
                              -std::numeric_limits<double>::min(),
                              std::numeric_limits<double>::max(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              payload_nan,
                              0.1,
                              1.0 / 3.0};
    for (std::size_t i = 0; i < n; ++i) v.push_back(special[i % 9] * (i < 9 ? 1.0 : static_cast<double>(i)));
    return v;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// A version 1.0 file with the header dict `dict` (padded as numpy pads it) and `values` doubles.
std::string with_header(const std::string& dict, std::size_t values) {
    std::string h = dict;
    h.append((64 - (10 + h.size() + 1) % 64) % 64, ' ');
    h += '\n';
    std::string out("\x93NUMPY\x01\x00", 8);
    out += static_cast<char>(h.size() & 0xff);
    out += static_cast<char>(h.size() >> 8);
    return out + h + std::string(values * sizeof(double), '\0');
}

/// The message of the std::invalid_argument that parse_npy throws on `bytes` ("" if none).
std::string refusal(const std::string& bytes) {
    try {
        io::parse_npy(bytes, "in.npy");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("npy: a plain array reads back with its shape and every value's bits", "[io][npy]") {
    for (const std::vector<std::size_t>& shape :
         {std::vector<std::size_t>{}, {0}, {1}, {7}, {3, 6}, {2, 3, 4}, {0, 6}}) {
        std::size_t n = 1;
        for (std::size_t d : shape) n *= d;
        const std::vector<double> v = awkward_values(n);
        const std::string bytes = io::npy_bytes(shape, v.data());
        INFO("shape of " << shape.size() << " axes, " << n << " values");
        const io::NpyArray a = io::parse_npy(bytes, "x.npy");
        CHECK(a.shape == shape);
        CHECK(a.fields.empty());
        CHECK(same_bits(a.data, v));
        CHECK(bytes.size() == io::parse_npy_header(bytes, "x.npy").data_offset + n * sizeof(double));
    }
}

TEST_CASE("npy: a structured array reads back with its field names as a last axis", "[io][npy]") {
    const std::vector<std::string> fields = {"eta_dp", "eta_mc", "theta"};
    const std::vector<double> v = awkward_values(5 * fields.size());
    const std::string bytes = io::npy_structured_bytes(5, fields, v.data());
    const io::NpyHeader h = io::parse_npy_header(bytes, "x.npy");
    CHECK(h.shape == std::vector<std::size_t>{5});
    CHECK(h.fields == fields);
    CHECK(h.values == 15);
    const io::NpyArray a = io::parse_npy(bytes, "x.npy");
    CHECK(a.shape == std::vector<std::size_t>{5, 3});
    CHECK(a.fields == fields);
    CHECK(same_bits(a.data, v));
    CHECK(io::npy_structured_header(5, fields) == bytes.substr(0, h.data_offset));
}

TEST_CASE("npy: the header is numpy's version 1.0 layout, padded to 64 bytes and ended by a newline", "[io][npy]") {
    const double x[12] = {};
    for (const std::string& bytes :
         {io::npy_bytes({12}, x), io::npy_bytes({2, 6}, x), io::npy_structured_header(4, {"a", "b", "c"})}) {
        REQUIRE(bytes.size() >= 10);
        CHECK(bytes.compare(0, 6, "\x93NUMPY") == 0);
        CHECK(bytes[6] == '\x01');
        CHECK(bytes[7] == '\x00');
        const std::size_t len = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
        CHECK((10 + len) % 64 == 0);
        REQUIRE(bytes.size() >= 10 + len);
        CHECK(bytes[10 + len - 1] == '\n');
        const std::string dict = bytes.substr(10, len);
        CHECK(dict.front() == '{');
        CHECK(dict.find("'fortran_order': False") != std::string::npos);
    }
    CHECK(io::npy_bytes({12}, x).find("'shape': (12,)") != std::string::npos);  // a Python tuple of one
    CHECK(io::npy_bytes({2, 6}, x).find("'shape': (2, 6)") != std::string::npos);
}

TEST_CASE("npy: a Fortran-order array is read in C order, and versions 2.0 and 3.0 are read", "[io][npy]") {
    // numpy.asfortranarray([[1, 2, 3], [4, 5, 6]]): the data column after column
    std::string f = with_header("{'descr': '<f8', 'fortran_order': True, 'shape': (2, 3), }", 6);
    const double column_major[6] = {1, 4, 2, 5, 3, 6};
    std::memcpy(&f[f.size() - sizeof column_major], column_major, sizeof column_major);
    const io::NpyArray a = io::parse_npy(f, "f.npy");
    CHECK(a.shape == std::vector<std::size_t>{2, 3});
    CHECK(a.data == std::vector<double>{1, 2, 3, 4, 5, 6});

    // the same dict behind a 4-byte header length
    const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }";
    for (const char version : {'\x02', '\x03'}) {
        std::string h = dict;
        h.append((64 - (12 + h.size() + 1) % 64) % 64, ' ');
        h += '\n';
        std::string b("\x93NUMPY", 6);
        b += version;
        b += '\x00';
        const std::uint32_t len = static_cast<std::uint32_t>(h.size());
        for (int i = 0; i < 4; ++i) b += static_cast<char>((len >> (8 * i)) & 0xff);
        const double v[2] = {0.5, -2};
        b += h + std::string(reinterpret_cast<const char*>(v), sizeof v);
        const io::NpyArray r = io::parse_npy(b, "v.npy");
        CHECK(r.data == std::vector<double>{0.5, -2});
    }
}

TEST_CASE("npy: malformed input is refused with one line naming the input and the problem", "[io][npy]") {
    const std::string good = with_header("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", 6);
    struct Case {
        std::string bytes;
        const char* expect;
    };
    const Case cases[] = {
        {"", "not a NumPy .npy file"},
        {"a,b,c\n1,2,3\n", "not a NumPy .npy file"},
        {good.substr(0, 9), "not a NumPy .npy file"},
        {std::string("\x93NUMPY\x04\x00", 8) + good.substr(8), "format version 4: expected 1, 2 or 3"},
        {good.substr(0, 40), "truncated .npy header"},
        {good.substr(0, good.size() - 1), ".npy data truncated: 47 bytes for 6 float64 values"},
        {with_header("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", 6), ".npy dtype '<f4'"},
        {with_header("{'descr': '>f8', 'fortran_order': False, 'shape': (2, 3), }", 6), ".npy dtype '>f8'"},
        {with_header("{'fortran_order': False, 'shape': (2, 3), }", 6), "has no 'descr'"},
        {with_header("{'descr': '<f8', 'fortran_order': False, }", 6), "has no 'shape'"},
        {with_header("{'descr': , 'fortran_order': False, 'shape': (2, 3), }", 6), "entry 'descr' has no value"},
        {with_header("{'descr': '<f8, 'fortran_order': False, 'shape': (2, 3), }", 6), ".npy dtype"},
        {with_header("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3, }", 6), "unbalanced brackets"},
        {with_header("{'descr': [('a', '<f8'), ('b', '<i4')], 'fortran_order': False, 'shape': (2,), }", 4),
         "field 'b' has dtype '<i4'"},
        {with_header("{'descr': [], 'fortran_order': False, 'shape': (2,), }", 4), "structured dtype without fields"},
        {with_header("{'descr': [(a)], 'fortran_order': False, 'shape': (2,), }", 4), "malformed .npy field"},
        {with_header("{'descr': '<f8', 'fortran_order': False, 'shape': (4611686018427387904, 4), }", 0),
         "too many values"},
    };
    for (const Case& c : cases) {
        INFO(c.bytes.substr(0, 120));
        const std::string m = refusal(c.bytes);
        CHECK(m.rfind("in.npy: ", 0) == 0);
        CHECK(m.find(c.expect) != std::string::npos);
        CHECK(m.find('\n') == std::string::npos);
    }
}
