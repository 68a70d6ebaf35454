// granvisc I/O: numbers as text, shortest round trip.
//
// shortest(x) is the shortest decimal text that reads back as exactly x (std::to_chars):
// 0.1 stays "0.1" (not 0.09999999999999999 as %.17g prints it), 0.005 stays "0.005", 1e-05 is
// "1e-05". Every number granvisc writes as text for another program (JSON, CSV, OpenFOAM
// dictionaries) goes through it, so that no float noise reaches a file and no digit is lost.
// Non-finite values are "nan", "inf", "-inf" (callers that write JSON write null instead).
#pragma once

#include <charconv>
#include <string>

namespace granvisc::io {

/// Append the shortest round-trip text of x to s.
inline void append_shortest(std::string& s, double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    s.append(buf, r.ptr);
}

/// The shortest text that reads back as exactly x.
inline std::string shortest(double x) {
    std::string s;
    append_shortest(s, x);
    return s;
}

}  // namespace granvisc::io
