#include "granvisc/element/element_scene.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "granvisc/rheology/params.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/scene/material_keys.hpp"

namespace granvisc::element {

using nlohmann::json;

void add_material_keys(scene::Schema& s) {
    // every declared one, its default the struct's; tau_y (von Mises only) follows the effects keys
    for (const rheology::MaterialParam* p = rheology::material_params_begin(); p != rheology::material_params_end();
         ++p)
        if (p != &scene::material_param("tau_y")) s.add(scene::material_key(*p, rheology::ViscosityParams{}));
    s.add(scene::string_key("effects.friction", "constant", "friction law", "--friction",
                            rheology::friction_law_names()));
    s.add(scene::string_key("effects.mn_calibration", "isochoric",
                            "k_MN: eq. 34 (MN = DP at theta = 0) or the meridians (MN = MC at +-30 deg)",
                            "--mn-calibration", rheology::mn_calibration_names()));
}

rheology::ViscosityParams viscosity_from_scene(const json& sc) {
    namespace rh = rheology;
    rh::ViscosityParams v;
    scene::material_from_scene(sc, v);  // the ranges were checked by scene::resolve (rheology::validate_ranges)
    const std::string f = scene::at(sc, "effects.friction").get<std::string>();
    v.friction.law = rh::friction_law_from_name(f);
    v.mn_calibration = rh::mn_calibration_from_name(scene::at(sc, "effects.mn_calibration").get<std::string>());
    // nu_max > nu_min, mu_2 > mu_s and mu_d > mu_s are left to rheology::validate, which names both values
    scene::default_i1n(sc, v.friction);
    return v;
}

namespace {
scene::Key tau_y_key() { return scene::material_key(scene::material_param("tau_y"), rheology::ViscosityParams{}); }
scene::Key pressure_key() {
    return scene::number_key("geometry.p", 1.0, "Pa", "pressure p", "--p", 0, std::numeric_limits<double>::infinity(),
                             false, false);
}
}  // namespace

const scene::Schema& viscosity_schema() {
    static const scene::Schema schema = [] {
        scene::Schema s;
        s.command = "element";
        add_material_keys(s);
        s.add(tau_y_key());
        s.add(pressure_key());
        return s;
    }();
    return schema;
}

const scene::Schema& scene_schema() {
    static const scene::Schema schema = [] {
        const double inf = std::numeric_limits<double>::infinity();
        scene::Schema s;
        s.command = "element";
        add_material_keys(s);
        s.add(tau_y_key());
        s.add(scene::numbers_key("geometry.tensor", nullptr, "1/s",
                                 "strain rate D: Dxx Dyy Dzz Dxy Dxz Dyz, or 9 components row-major", "--tensor", -inf,
                                 inf));
        s.add(scene::string_key(
            "geometry.batch", nullptr,
            "many tensors from this file ('-': stdin): CSV, JSON lines or .npy, rows Dxx Dyy Dzz Dxy Dxz Dyz [p]",
            "--batch"));
        s.add(pressure_key());
        s.add(scene::boolean_key("geometry.table1", false, "the paper's Table 1 (three tensors)", "--table1"));
        s.add(scene::integer_key("geometry.lode_sweep", 0, "N Lode angles from -30 to 30 deg (Fig. 3 data); 0: none",
                                 "--lode-sweep", 0, 1000000));
        std::vector<std::string> choices = model_names();
        choices.push_back("auto");
        json defaults = json::array();
        for (Model m : default_models()) defaults.push_back(name(m));
        s.add(scene::names_key("effects.yield_surface", defaults,
                               "yield surfaces to evaluate; auto: the simplest accurate enough for this tensor",
                               "--models", choices));
        s.add(scene::number_key("effects.auto_tolerance", 0.01, "",
                                "relative ||T_dev|| error that auto accepts from DP", "--auto-tol", 0, 1, true, true));
        s.add(scene::string_key("output.svg", nullptr,
                                "draw Fig. 3 (the surfaces in the deviatoric plane) into this SVG file", "--svg"));
        s.add(scene::string_key("output.out", nullptr,
                                "--batch: write the results into this file (default stdout), same format", "--out"));
        s.add(scene::boolean_key("output.strict", false,
                                 "--batch: stop at the first bad row (default: report it, go on)", "--strict"));
        s.add(scene::boolean_key("output.json", false, "one JSON document on stdout instead of text", "--json"));
        s.add(scene::boolean_key("output.force", false, "overwrite an existing output file", "--force"));
        return s;
    }();
    return schema;
}

Request request_from_scene(const json& sc) {
    Request r;
    r.setup.viscosity = viscosity_from_scene(sc);
    r.setup.p = scene::at(sc, "geometry.p").get<double>();
    const json& tau = scene::at(sc, "material.tau_y");
    r.setup.tau_y = tau.is_null() ? -1.0 : tau.get<double>();
    const json& t = scene::at(sc, "geometry.tensor");
    if (!t.is_null()) {
        r.tensor = t.get<std::vector<double>>();
        if (r.tensor.size() != 6 && r.tensor.size() != 9)
            throw scene::SceneError("geometry.tensor: " + std::to_string(r.tensor.size()) +
                                    " numbers: expected 6 (Dxx Dyy Dzz Dxy Dxz Dyz) or 9 (row-major)");
    }
    const json& b = scene::at(sc, "geometry.batch");
    if (!b.is_null()) r.batch = b.get<std::string>();
    if (!scene::at(sc, "output.out").is_null()) r.batch_out = scene::at(sc, "output.out").get<std::string>();
    r.strict = scene::at(sc, "output.strict").get<bool>();
    r.table1 = scene::at(sc, "geometry.table1").get<bool>();
    r.lode_sweep = scene::at(sc, "geometry.lode_sweep").get<int>();
    if (r.lode_sweep == 1)
        throw scene::SceneError("geometry.lode_sweep: 1 is out of range: expected 0 (none) or 2 ... 1000000");
    r.auto_tolerance = scene::at(sc, "effects.auto_tolerance").get<double>();
    r.setup.models.clear();
    for (const auto& m : scene::at(sc, "effects.yield_surface")) {
        const std::string name = m.get<std::string>();
        if (name == "auto") {
            r.auto_surface = true;
            continue;
        }
        r.setup.models.push_back(model_from_name(name));
    }
    if (r.setup.models.empty() && !r.auto_surface)
        throw scene::SceneError("effects.yield_surface: expected at least one of " +
                                rheology::join_names(model_names()) + ", auto");
    const int modes =
        (r.tensor.empty() ? 0 : 1) + (r.table1 ? 1 : 0) + (r.lode_sweep > 0 ? 1 : 0) + (r.batch.empty() ? 0 : 1);
    if (modes > 1) throw scene::SceneError("geometry: tensor, batch, table1 and lode_sweep are exclusive: give one");
    if (modes == 0 && scene::at(sc, "output.svg").is_null())
        throw scene::SceneError(
            "geometry: expected one of tensor (--tensor), batch (--batch FILE), table1 (--table1), lode_sweep "
            "(--lode-sweep N), or output.svg (--svg FILE)");
    if (r.batch.empty() && !r.batch_out.empty())
        throw scene::SceneError("output.out: only with geometry.batch (--batch FILE)");
    if (!r.batch.empty() && !scene::at(sc, "output.svg").is_null())
        throw scene::SceneError("output.svg: not with geometry.batch");
    return r;
}

}  // namespace granvisc::element
