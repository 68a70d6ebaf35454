// granvisc scenes: numbers typed on the command line, parsed strictly.
//
// One parser for every numeric flag (lists and integers included): decimal notation only,
// [+-]digits[.digits][(e|E)[+-]digits] with at least one digit, or a fraction a/b of two such
// numbers (so that a cell size can be given as 1/600). Refused, with the reason: anything else
// (hex such as 0x10, inf, nan, white space, trailing characters), a value whose magnitude
// exceeds the double range (1e400: "out of range", never "not a number"), and a non-zero value
// too small to be represented even as a denormal (1e-400, which would silently become 0).
// Denormal values (1e-320) are kept: the parameter's own range decides whether they make sense.
#pragma once

#include <string>
#include <string_view>

namespace granvisc::scene {

struct NumberText {
    bool ok = false;
    double value = 0;
    std::string why;  ///< when !ok: "is not a number", "is out of range: ...", ...
};

/// Parse `text` as described above (fractions only when allow_fraction).
NumberText parse_number_text(std::string_view text, bool allow_fraction = true);

}  // namespace granvisc::scene
