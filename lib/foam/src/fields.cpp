// granvisc foam: the initial fields in 0/ (U, p_rgh, alpha.sand, alpha.air). The wedge and
// the empty axis take their constraint types from OpenFOAM's caseDicts/setConstraintTypes.
// Walls (bottom, outer): no slip. Top: open to the atmosphere, total pressure 0.
#include "format.hpp"
#include "granvisc/foam/dictionaries.hpp"

namespace granvisc::foam {

using detail::num;

namespace {
const char* constraints = "    #includeEtc \"caseDicts/setConstraintTypes\"\n\n";
}

std::string field_u() {
    std::string s = detail::header("volVectorField", "0", "U");
    s += "dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   uniform (0 0 0);\n\nboundaryField\n{\n";
    s += constraints;
    s += "    bottom\n    {\n        type            noSlip;\n    }\n"
         "    outer\n    {\n        type            noSlip;\n    }\n"
         "    top\n    {\n        type            pressureInletOutletVelocity;\n"
         "        value           uniform (0 0 0);\n    }\n}\n";
    s += detail::footer();
    return s;
}

std::string field_p_rgh() {
    std::string s = detail::header("volScalarField", "0", "p_rgh");
    s += "dimensions      [1 -1 -2 0 0 0 0];\n\ninternalField   uniform 0;\n\nboundaryField\n{\n";
    s += constraints;
    s += "    bottom\n    {\n        type            fixedFluxPressure;\n        value           uniform 0;\n    }\n"
         "    outer\n    {\n        type            fixedFluxPressure;\n        value           uniform 0;\n    }\n"
         "    top\n    {\n        type            totalPressure;\n        p0              uniform 0;\n"
         "        value           uniform 0;\n    }\n}\n";
    s += detail::footer();
    return s;
}

std::string field_alpha(const std::string& phase, double value_inside, double value_above) {
    std::string s = detail::header("volScalarField", "0", "alpha." + phase);
    s += "dimensions      [0 0 0 0 0 0 0];\n\ninternalField   uniform " + num(value_inside) + ";\n\nboundaryField\n{\n";
    s += constraints;
    s += "    bottom\n    {\n        type            zeroGradient;\n    }\n"
         "    outer\n    {\n        type            zeroGradient;\n    }\n"
         "    top\n    {\n        type            inletOutlet;\n        inletValue      uniform " +
         num(value_above) + ";\n        value           uniform " + num(value_above) + ";\n    }\n}\n";
    s += detail::footer();
    return s;
}

}  // namespace granvisc::foam
