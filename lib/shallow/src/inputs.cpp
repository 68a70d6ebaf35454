// granvisc shallow: the study's parameters (see inputs.hpp).
#include "granvisc/shallow/inputs.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "granvisc/rheology/material.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::shallow {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;
using rh::Parameter;
using rh::ParamGroup;

namespace {

Parameter in_group(Parameter p, ParamGroup g) {
    p.in(g);
    return p;
}

}  // namespace

std::vector<Parameter> parameters(Inputs& in) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    using G = ParamGroup;
    s1::MarchOptions& m = in.march;
    std::vector<Parameter> rows = {
        in_group(rh::text("mode", in.mode,
                          "1d: uniform layer, error against Bagnold; quasi2d: laterally spreading layer, epsilon sweep",
                          {"1d", "quasi2d"}),
                 G::geometry),
        in_group(rh::numbers("eps", in.eps, "", "aspect ratios eps = H/L of the sweep").range(1e-6, 10), G::geometry),
    };
    for (auto& p : s1::layer_parameters(in.layer)) rows.push_back(std::move(p));
    std::vector<Parameter> more = {
        in_group(rh::choice("width_shape", in.spread.width_shape, "quasi2d: shape of the channel width b(x)/b(0)"),
                 G::geometry),
        in_group(rh::number("width_ratio", in.spread.width_ratio, "", "quasi2d: b(x_end)/b(0)").range(0, inf, true),
                 G::geometry),
        in_group(rh::number("length_factor", in.spread.length_factor, "", "quasi2d: x_end / L").range(0, inf, true),
                 G::geometry),
    };
    for (auto& p : more) rows.push_back(std::move(p));
    for (auto& p : rh::select_parameters(rh::material_parameters(in.layer.viscosity),
                                         {"rho", "rho_s", "grain_diameter", "mu_s", "mu_2", "i_0", "nu_min", "nu_max"}))
        rows.push_back(std::move(p));
    more = {
        in_group(rh::names("yield_surface", in.models, rh::surface_names(true, {"auto"}),
                           "yield surfaces (dp is the reference); auto: the simplest accurate enough")
                     .named_by("--models"),
                 G::effects),
    };
    for (auto& p : more) rows.push_back(std::move(p));
    for (auto& p : rh::select_parameters(rh::effect_parameters(in.layer.viscosity), {"mn_calibration"}))
        rows.push_back(std::move(p));
    more = {
        in_group(rh::number("tol", in.sweep.tol, "",
                            "relative difference vs DP that matters (threshold, and auto's tolerance)")
                     .range(0, 1, true, true),
                 G::effects),
        in_group(rh::integer("nz", m.nz, "cells across the depth N_z").range(2, 100000), G::numerics),
        in_group(rh::number("rtol", m.ida.rtol, "", "IDA relative tolerance").range(0, 1, true, true), G::numerics),
        in_group(rh::number("atol", m.ida.atol, "", "IDA absolute tolerance (scaled unknowns)").range(0, 1, true, true),
                 G::numerics),
        in_group(rh::integer("max_steps", m.ida.max_steps, "IDA step limit").range(1, 1e9), G::numerics),
        in_group(rh::choice("formulation", m.formulation,
                            "quasi2d: transient (time-dependent on N_x stations, full tensor, hydrostatic gradient) or "
                            "march (fast reduced model: viscosity without D_xx, no hydrostatic gradient)"),
                 G::numerics),
        in_group(rh::integer("nx", m.nx, "quasi2d transient: stations N_x downstream of the inlet").range(2, 4096),
                 G::numerics),
        in_group(rh::number("x_stretch", m.x_stretch, "",
                            "quasi2d transient: last / first station spacing (geometric; 1 = uniform)")
                     .range(1, 1000),
                 G::numerics),
        in_group(rh::number("transient_steady_tol", m.steady_tol, "",
                            "quasi2d transient: steady when max|dU/dt|, |dh/dt| (scaled by U0, H per L/U0) < this")
                     .range(0, 1, true, true),
                 G::numerics),
        in_group(rh::choice("linear_solver", m.linear_solver,
                            "quasi2d transient: spgmr (Krylov, exact block lower-triangular preconditioner) or band "
                            "(direct)"),
                 G::numerics),
        in_group(rh::integer("stations", m.stations, "quasi2d march: output stations along x").range(2, 1e6),
                 G::numerics),
        in_group(rh::number("flow_floor", m.flow_floor, "",
                            "quasi2d: flowing region ||D|| >= this x max ||D|| at the station")
                     .range(0, 1, false, true),
                 G::numerics),
        in_group(
            rh::number("lode_bin_deg", m.lode_bin_deg, "deg", "quasi2d: Lode-angle bin of the dissipation histogram")
                .range(0, 60, true),
            G::numerics),
        in_group(
            rh::number("fit_eps_max", in.sweep.fit_eps_max, "", "largest eps in the exponent fit").range(0, inf, true),
            G::numerics),
        in_group(rh::integer("threads", in.sweep.threads, "worker threads (results do not depend on it)").range(1, 256),
                 G::numerics),
        in_group(
            rh::number("steady_tol", in.one_d.steady_tol, "", "1d: steady when max|du/dt| sqrt(H/g)/sqrt(gH) < this")
                .range(0, 1, true),
            G::numerics),
        in_group(rh::number("shallow_eps_max", in.spread.shallow_eps_max, "",
                            "quasi2d: warn above this eps (shallowness violated)")
                     .range(0, inf, true),
                 G::numerics),
        in_group(rh::text("svg", in.svg, "quasi2d: write max|theta| against eps (log-log, with eq. 45) to this file")
                     .optional(),
                 G::output),
        in_group(rh::text("folder", in.out,
                          "write the depth profiles (CSV, JSON) and their figures (SVG) to this folder (created "
                          "fresh; refused if it exists, unless --force)")
                     .optional()
                     .named_by("--out"),
                 G::output),
        in_group(rh::boolean("json", in.json, "print one JSON document on stdout"), G::output),
        in_group(rh::boolean("force", in.force, "overwrite an existing --svg file or --out folder"), G::output),
    };
    for (auto& p : more) rows.push_back(std::move(p));
    return rows;
}

void finish(Inputs& in) {
    in.one_d.nz = in.march.nz;
    in.one_d.ida = in.march.ida;
}

}  // namespace granvisc::shallow
