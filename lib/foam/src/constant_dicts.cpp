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

/// "name  [dimensions] value;  // note" of a declared parameter's entry (rheology::MaterialParam,
/// collapse::CaseParam), without the newline.
template <class Param>
std::string entry(const Param& p, double typed) {
    int dims[7];
    if (!rheology::foam_dimensions(p.unit, dims))
        throw std::logic_error(std::string("material parameter ") + p.name + ": no OpenFOAM dimensions for its unit '" +
                               p.unit + "' (rheology/material.hpp)");
    std::string s = entry_name(p.foam.name);
    if (!rheology::dimensionless(dims)) {
        s += "[";
        for (int i = 0; i < 7; ++i) {
            if (i) s += ' ';
            s += std::to_string(dims[i]);
        }
        s += "] ";
    }
    s += num(typed) + ";";
    if (*p.foam.note) s += std::string("  // ") + p.foam.note;
    return s;
}

/// The comment of the "friction" entry: the law's formula.
std::string friction_note(rheology::FrictionLaw law) {
    if (law == rheology::FrictionLaw::mu_i) return "mu(I) = muS + (mu2 - muS) I/(I0 + I), I = 2||D|| d/sqrt(p/rhoS)";
    return "Barker & Gray 2017: (muS I0 + muD I + muInf I^2)/(I0 + I) for I >= I1N, sqrt(alphaReg/ln(A/I)) below; "
           "I = 2||D|| d/sqrt(p/rhoS)";
}

std::string sand_phase(const collapse::CollapseCase& c, const OpenfoamOptions& o, const std::string& indent) {
    const rheology::ViscosityParams& v = c.sand;
    const std::string model = plugin_model_name(v.surface);
    const std::string i2 = indent + "    ", i3 = i2 + "    ";
    std::string s = indent + "sand\n" + indent + "{\n";
    s += i2 + "transportModel  " + model + ";\n";
    s += i2 + model + "Coeffs\n" + i2 + "{\n";
    const rheology::FrictionLaw law = v.friction.law;
    bool law_entries = false;  // the law's own entries follow its "friction" line
    for (const rheology::MaterialParam* p : rheology::foam_entries()) {
        if (!rheology::foam_reads(*p, law)) continue;
        if (p->foam.read == rheology::FoamRead::by_law && !law_entries) {
            s += i3 + entry_name("friction") + rheology::info(law).openfoam_name + ";  // " + friction_note(law) + "\n";
            law_entries = true;
        }
        s += i3 + entry(*p, rheology::typed_value(*p, v));
        if (!rheology::law_uses(*p, law))  // phi, read by the plug-in whatever the law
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
    std::vector<const collapse::CaseParam*> entries;  // the air's (collapse/case.hpp), in their order
    for (const collapse::CaseParam* p = collapse::case_params_begin(); p != collapse::case_params_end(); ++p)
        if (p->air_field && p->foam.read != rheology::FoamRead::none) entries.push_back(p);
    std::sort(entries.begin(), entries.end(),
              [](const collapse::CaseParam* a, const collapse::CaseParam* b) { return a->foam.order < b->foam.order; });
    for (const collapse::CaseParam* p : entries) s += i2 + entry(*p, collapse::field(*p, c)) + "\n";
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
