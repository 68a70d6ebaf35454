// granvisc collapse --sweep-aspect: the flags of the aspect-ratio sweep and its command. No
// physics here: the sweep, its report and its figure are granvisc::collapse_sweep.
#include "collapse_sweep.hpp"

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>

#include "cli_common.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/aspect_sweep.hpp"
#include "granvisc/collapse/aspect_sweep_report.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"
#include "provenance.hpp"

namespace granvisc::app {

namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;
using nlohmann::json;

void bind_sweep_keys(SceneBinder& b, CollapseSweepOptions& o) {
    using scene::number_key, scene::integer_key, scene::string_key, scene::numbers_key;
    const double inf = std::numeric_limits<double>::infinity();
    b.bind(numbers_key("geometry.sweep_aspect", nullptr, "",
                       "aspect ratios a = h0/r0 of a sweep over cylinders made from the case (null: no sweep); "
                       "each > 0, increasing",
                       "--sweep-aspect", 0, inf, true),
           &o.aspects, true);
    b.bind(string_key("geometry.sweep_held_fixed", {}, "what the sweep keeps of the case: its volume or its r0",
                      "--sweep-hold", {"volume", "r0"}),
           &o.held);
    b.bind(number_key("numerics.sweep_cells", {}, "", "sweep: cells per reference length (--sweep-cells-along)",
                      "--sweep-cells", 2, 10000),
           &o.cells);
    b.bind(string_key("numerics.sweep_cells_along", {},
                      "sweep: the reference length of the cell: h0, r0, or the shorter of the two",
                      "--sweep-cells-along", {"h0", "r0", "shorter"}),
           &o.along);
    b.bind(number_key("numerics.sweep_t_factor", {}, "", "sweep: t_end = factor x sqrt(h0/g)", "--sweep-t-factor", 0,
                      1000, true),
           &o.t_factor);
    b.bind(integer_key("numerics.sweep_workers", {},
                       "sweep: collapses run at the same time, each on --threads threads (0: the idle cores, one "
                       "thread each)",
                       "--sweep-workers", 0, 256),
           &o.workers);
    b.bind(number_key("output.sweep_tol", {}, "",
                      "sweep: the change of the deposit (runout or body contour) against DP that matters",
                      "--sweep-tol", 0, 1, true, true),
           &o.tol);
}

bool sweep_requested(const json& scene) { return SceneBinder::is_set(scene, "geometry.sweep_aspect"); }

void run_collapse_sweep(const co::CollapseCase& base, const collapse::RunSettings& settings,
                        const CollapseSweepOptions& o, const CollapseSweepContext& ctx) {
    // keys the sweep sets per a itself, or that belong to another way of running
    for (const char* path :
         {"numerics.cell", "numerics.t_end", "numerics.write_times", "geometry.domain_r", "geometry.domain_z",
          "output.openfoam", "effects.diagnostics", "output.vtk_format", "output.lode_field_time"})
        if (SceneBinder::is_set(ctx.scene, path) && ctx.binder.changed(ctx.scene, path))
            throw UsageError(std::string(ctx.binder.schema().find(path)->flag) + " " +
                             io::shown(scene::at(ctx.scene, path).dump()) +
                             ": not used by --sweep-aspect (it sets the cell, domain and times per a: see "
                             "--sweep-cells, --sweep-t-factor)");
    if (o.aspects.empty()) throw UsageError("--sweep-aspect: expected at least one aspect ratio a = h0/r0 > 0");
    co::AspectSweepParams p;
    p.aspects = o.aspects;
    p.held = co::held_fixed_from_string(o.held);
    p.along = co::cells_along_from_string(o.along);
    p.cells = o.cells;
    p.tol = o.tol;
    p.t_factor = o.t_factor;
    p.contour_levels = ctx.contour_levels;
    p.models.clear();
    for (const auto& m : ctx.models) {
        if (m == "auto")
            throw UsageError(
                "--models auto: the sweep runs every model it is given, and checks auto's rule on each "
                "a (\"auto\" in its report): expected dp, mc, mn");
        const rh::Surface s = rh::surface_from_name(m, true);
        if (std::find(p.models.begin(), p.models.end(), s) == p.models.end()) p.models.push_back(s);
    }
    p.models.erase(std::remove(p.models.begin(), p.models.end(), rh::Surface::drucker_prager), p.models.end());
    p.models.insert(p.models.begin(), rh::Surface::drucker_prager);  // the reference
    try {
        co::validate(p);
        for (double a : p.aspects) co::aspect_case(base, a, p);  // every case checked before any run
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--sweep-aspect: ") + e.what());
    }
    std::string out = ctx.out;
    if (!out.empty()) out = io::check_output_target("--out", out, io::TargetKind::folder, ctx.force).string();
    if (dry_run_stop(ctx.dry_run)) return;
    const std::size_t runs = p.aspects.size() * p.models.size();
    p.threads_per_run = std::max(1, ctx.threads);
    p.workers = o.workers > 0 ? o.workers : std::max(1, axisym::set_threads(0) / p.threads_per_run);
    p.workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(p.workers), runs));
    std::unique_ptr<io::StagedFolder> folder;
    if (!out.empty()) folder = std::make_unique<io::StagedFolder>(out, ctx.force);
    const co::AspectSweepResult r = co::run_aspect_sweep(base, p, settings);
    json doc = co::aspect_sweep_json(r, p, base);
    doc["output"] = out.empty() ? json(nullptr) : json(out);
    doc = described(doc, "collapse-sweep", ctx.scene);
    if (folder) {
        io::write_file_atomic(folder->file("sweep.json"), doc.dump(2) + "\n");
        io::write_file_atomic(folder->file("sweep.svg"), co::aspect_sweep_svg(r, p));
        io::write_file_atomic(folder->file("sweep.txt"), co::aspect_sweep_text(r, p));
        folder->commit();
    }
    if (ctx.json) print_json(doc);
    else std::cout << co::aspect_sweep_text(r, p) << (out.empty() ? "" : "output: " + out + "\n");
    for (const auto& ar : r.runs)
        if (!ar.run.completed())
            throw ComputationError("--sweep-aspect: a = " + fmt(ar.a) + ", " + ar.run.model + ": " +
                                   co::status_text(ar.run));
}

}  // namespace granvisc::app
