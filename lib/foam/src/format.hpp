// granvisc foam (private): formatting of OpenFOAM dictionaries.
//
// num() writes the shortest decimal that reads back as the same double (io::shortest), so a
// dictionary carries exactly the numbers of the CollapseCase (derived ones, such as the write
// interval, are computed without float noise where they are computed); header() is the FoamFile
// block every OpenFOAM file starts with.
#pragma once

#include <string>

#include "granvisc/io/number.hpp"

namespace granvisc::foam::detail {

inline std::string num(double v) { return io::shortest(v); }

inline std::string vec(double x, double y, double z) {
    std::string s(1, '(');  // appended piecewise: g++ 12 warns (-Wrestrict) on "(" + string
    s.append(num(x)).append(1, ' ').append(num(y)).append(1, ' ').append(num(z)).append(1, ')');
    return s;
}

/// The FoamFile header and the banner line; `location` may be empty.
inline std::string header(const std::string& cls, const std::string& location, const std::string& object) {
    std::string s =
        "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "  Written by granvisc (Rauter, Barker & Fellin 2020 granular collapse).\n"
        "  OpenFOAM v1912 syntax.\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " +
        cls + ";\n";
    if (!location.empty()) s += "    location    \"" + location + "\";\n";
    s += "    object      " + object +
         ";\n}\n"
         "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return s;
}

inline const char* footer() {
    return "\n// ************************************************************************* //\n";
}

}  // namespace granvisc::foam::detail
