// granvisc foam: constant/ dictionaries (transportProperties with the plug-in's coefficients in
// kinematic units, g, hRef, turbulenceProperties); see dictionaries.hpp for the mapping.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "format.hpp"
#include "granvisc/foam/dictionaries.hpp"
#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/material.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granularCoeffs.H"

namespace granvisc::foam {

using detail::num;

std::string plugin_model_name(rheology::Surface s) {
    const rheology::SurfaceInfo& e = rheology::info(s);
    if (e.openfoam_model[0] == '\0')
        throw std::invalid_argument("sand.surface: " +
                                    rheology::unknown_name_message("yield surface of the OpenFOAM plug-in", e.name,
                                                                   rheology::openfoam_surface_names()));
    return e.openfoam_model;
}

namespace {

/// An entry's name, padded to the column of the values.
std::string entry_name(const std::string& name) {
    return name + std::string(name.size() < 16 ? 16 - name.size() : 1, ' ');
}

/// "name  [dimensions] value;  // note" of a parameter's entry (granularCoeffs.H), without the
/// newline.
std::string entry(const rheology::Parameter& p, const CoeffEntry& e) {
    int dims[7];
    if (!dimensionsOf(p.unit, dims))
        throw std::logic_error("material parameter " + p.name + ": no OpenFOAM dimensions for its unit '" + p.unit +
                               "' (granularCoeffs.H)");
    std::string s = entry_name(e.entry);
    if (!dimensionless(dims)) {
        s += "[";
        for (int i = 0; i < 7; ++i) {
            if (i) s += ' ';
            s += std::to_string(dims[i]);
        }
        s += "] ";
    }
    s += num(p.typed()) + ";";
    if (*e.note) s += std::string("  // ") + e.note;
    return s;
}

/// The comment of the "friction" entry: the law's formula.
std::string friction_note(rheology::FrictionLaw law) {
    if (law == rheology::FrictionLaw::mu_i) return "mu(I) = muS + (mu2 - muS) I/(I0 + I), I = 2||D|| d/sqrt(p/rhoS)";
    return "Barker & Gray 2017: (muS I0 + muD I + muInf I^2)/(I0 + I) for I >= I1N, sqrt(alphaReg/ln(A/I)) below; "
           "I = 2||D|| d/sqrt(p/rhoS)";
}

std::string sand_phase(const collapse::CollapseCase& c, const OpenfoamOptions& o, const std::string& indent) {
    rheology::ViscosityParams v = c.sand;
    const std::vector<rheology::Parameter> rows = rheology::material_parameters(v);
    const std::string model = plugin_model_name(v.surface);
    const std::string i2 = indent + "    ", i3 = i2 + "    ";
    std::string s = indent + "sand\n" + indent + "{\n";
    s += i2 + "transportModel  " + model + ";\n";
    s += i2 + model + "Coeffs\n" + i2 + "{\n";
    const rheology::FrictionLaw law = v.friction.law;
    bool law_entries = false;  // the law's own entries follow its "friction" line
    for (const CoeffEntry& e : sandCoeffs) {
        const rheology::Parameter& p = *rheology::find_parameter(rows, e.parameter);
        if (!reads(e, p, law)) continue;
        if (e.read == CoeffRead::byLaw && !law_entries) {
            s += i3 + entry_name("friction") + rheology::info(law).openfoam_name + ";  // " + friction_note(law) + "\n";
            law_entries = true;
        }
        s += i3 + entry(p, e);
        if (!rheology::law_uses(p, law))  // phi, read by the plug-in whatever the law
            s += " (mu = sin(phi) of the constant law; mu(I) does not use it)";
        s += "\n";
    }
    if (v.surface == rheology::Surface::matsuoka_nakai)
        s += i3 + "calibration     " + std::string(rheology::to_string(v.mn_calibration)) +
             ";  // k_MN, eq. 34 or the meridians\n";
    s += i3 + "pName           p;  // static pressure [Pa]\n";
    s += i3 + "writeInputs     " + std::string(o.write_inputs ? "true" : "false") + ";  // write D_, p_ used\n";
    s += i2 + "}\n";
    s += i2 + "rho             [1 -3 0 0 0 0 0] " + num(v.rho) + ";\n";
    s += indent + "}\n";
    return s;
}

std::string air_phase(const collapse::CollapseCase& c, const std::string& indent) {
    const std::string i2 = indent + "    ";
    std::string s = indent + "air\n" + indent + "{\n";
    s += i2 + "transportModel  Newtonian;\n";
    collapse::Air air = c.air;
    const std::vector<rheology::Parameter> rows = collapse::air_parameters(air);
    for (const CoeffEntry& e : airCoeffs) s += i2 + entry(*rheology::find_parameter(rows, e.parameter), e) + "\n";
    s += indent + "}\n";
    return s;
}

}  // namespace

std::string transport_properties(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    std::string s = detail::header("dictionary", "constant", "transportProperties");
    s += "// Sand: granvisc's granular viscosity (Rauter, Barker & Fellin 2020), evaluated by the\n"
         "// plug-in with granvisc's own rheology kernel; ||D|| = sqrt(tr(dev(D)^2)/2) (eq. 8).\n";
    if (o.solver == Solver::inter_foam) {
        s += "phases          (sand air);\n\n";
        s += sand_phase(c, o, "");
        s += "\n";
        s += air_phase(c, "");
        s += "\nsigma           [1 0 -2 0 0 0 0] 0;\n";
    } else {
        s += "phases\n(\n";
        s += sand_phase(c, o, "    ");
        s += air_phase(c, "    ");
        s += ");\n\nsigmas\n(\n    (sand air) 0\n);\n";
    }
    s += detail::footer();
    return s;
}

std::string gravity(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    std::string s = detail::header("uniformDimensionedVectorField", "constant", "g");
    if (o.domain == Domain::slope) {
        const double b = o.slope.slope;
        s += "// Tilted by the slope " + num(b * 180.0 / rheology::pi) +
             " deg: x runs down the plane, z is normal to it.\n";
        s += "dimensions      [0 1 -2 0 0 0 0];\nvalue           " +
             detail::vec(c.gravity * std::sin(b), 0, -c.gravity * std::cos(b)) + ";\n";
    } else {
        s += "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 0 " + num(-c.gravity) + ");\n";
    }
    s += detail::footer();
    return s;
}

double h_ref_value(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    if (o.domain != Domain::slope) return c.geometry.domain_z;
    // OpenFOAM: gh = g.x - (g . |g_i|/|g|) hRef; with g = |g| (sin b, 0, -cos b) this is
    // |g| (sin b x - cos b z) - |g| (sin^2 b - cos^2 b) hRef, zero at the top's highest point
    // (x = 0, z = H) for hRef = H cos b / cos 2b; along the top gh = |g| sin b x >= 0
    const double b = o.slope.slope;
    return c.geometry.domain_z * std::cos(b) / std::cos(2.0 * b);
}

std::string h_ref(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    std::string s = detail::header("uniformDimensionedScalarField", "constant", "hRef");
    if (o.domain == Domain::slope)
        s += "// Reference of p_rgh = p - rho gh: hRef = H cos(b)/cos(2b), so that gh = 0 at the open top's\n"
             "// highest point (x = 0) and >= 0 along the top; p >= 0 in the initial guess.\n";
    else s += "// Reference height of p_rgh = p - rho g (z - hRef): the open top, where p = 0.\n";
    s += "dimensions      [0 1 0 0 0 0 0];\nvalue           " + num(h_ref_value(c, o)) + ";\n";
    s += detail::footer();
    return s;
}

std::string turbulence_properties() {
    std::string s = detail::header("dictionary", "constant", "turbulenceProperties");
    s += "simulationType  laminar;\n";
    s += detail::footer();
    return s;
}

}  // namespace granvisc::foam
