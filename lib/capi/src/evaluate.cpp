// granvisc C interface: granvisc_evaluate - many tensors on one yield surface, as `granvisc
// element --batch` evaluates them: the parameters resolved as the element scene's keys
// (element::viscosity_parameters), each tensor checked by the batch's row check, the vectorised
// kernel through element::BatchEvaluator, NaN for a tensor that cannot be evaluated and the
// batch's warnings, one per kind (element/batch_table.hpp).
#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "capi_state.hpp"
#include "granvisc/element/batch_eval.hpp"
#include "granvisc/element/batch_table.hpp"
#include "granvisc/element/element_scene.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/rheology/well_posedness.hpp"

namespace el = granvisc::element;
namespace rh = granvisc::rheology;
namespace sc = granvisc::scene;
using nlohmann::json;

namespace {

/// Where a tensor is, for the warnings: its index in the arrays (0-based, as in C and numpy).
std::string index_place(const granvisc::io::BadRow& b) { return "index " + std::to_string(b.row); }

/// What the batch is evaluated with: the resolved parameters, p the common pressure (p_stride 0).
el::Setup setup_from(const granvisc_params* prm, rh::Surface surface, const double* p, std::size_t p_stride) {
    el::Inputs in;
    const sc::Schema schema{"element", el::viscosity_parameters(in)};
    granvisc::capi::Overrides over = granvisc::capi::overrides(prm, schema);
    if (p_stride == 0 && p) granvisc::capi::put(over.file, "geometry.p", p[0]);  // checked as --p is
    const sc::Resolution res = sc::resolve(schema, over.file, over.flags);
    el::Setup s;
    s.viscosity = in.viscosity;
    sc::default_i1n(res, s.viscosity.friction);
    s.p = in.p;
    s.tau_y = res.set("material.tau_y") ? in.viscosity.tau_y : -1.0;
    s.models = {surface};
    s.validate();
    return s;
}

}  // namespace

extern "C" int granvisc_evaluate(const granvisc_params* prm, const char* surface, unsigned flags, size_t n,
                                 const double* d, const double* p, size_t p_stride, double* eta, double* nu,
                                 double* radius, double* ratio, double* theta) {
    return granvisc::capi::guarded([&] {
        if (n > 0 && (!d || !p)) throw std::invalid_argument("d, p: NULL");
        const rh::Surface s = surface ? rh::surface_from_name(surface) : rh::ViscosityParams{}.surface;
        const el::Setup setup = setup_from(prm, s, p, p_stride);
        const std::string ill_posed = rh::low_branch_warning(setup.viscosity.friction);
        const std::vector<rh::Surface> surfaces = {s};

        // Chunk by chunk (its tensors still in cache): each tensor checked, the chunk evaluated
        // (a bad tensor goes through the kernel like the others, which copes with any input),
        // the bad ones' outputs set to NaN. Under GRANVISC_STRICT the first bad one is refused.
        const bool vm_needs_p = el::batch_vm_needs_p(surfaces, setup.tau_y), p_per_row = p_stride != 0;
        const el::BatchEvaluator eval(surfaces, setup.viscosity, setup.tau_y);
        const rh::Sym3* dd = reinterpret_cast<const rh::Sym3*>(d);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        auto at = [](double* o, std::size_t i) { return o ? o + i : nullptr; };
        std::vector<el::BatchBadRow> bad;
        el::BatchTableRun run;
        constexpr std::size_t chunk = 4096;
        for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
            const std::size_t m = std::min(chunk, n - i0), bad_from = bad.size();
            std::size_t traces = 0;
            if (el::batch_rows_ok(d + 6 * i0, p + i0 * p_stride, p_stride, m, p_per_row, vm_needs_p, traces))
                run.note_traces(dd + i0, m, i0, traces);
            else
                for (std::size_t i = i0; i < i0 + m; ++i) {
                    const double* di = d + 6 * i;
                    const double pi = p[i * p_stride];
                    if (el::batch_row_ok(di, pi, p_per_row, vm_needs_p)) {
                        run.note_trace(dd[i], i);
                        continue;
                    }
                    el::BatchBadRow b;
                    b.row = i;
                    el::batch_row_problem(di, pi, p_per_row, vm_needs_p, b);
                    if (flags & GRANVISC_STRICT)
                        throw std::invalid_argument(el::batch_strict_message("tensors", b, index_place, "strict"));
                    bad.push_back(std::move(b));
                }
            const el::BatchSurfaceOut out{at(eta, i0), at(nu, i0), at(radius, i0), at(ratio, i0), 1};
            eval(dd + i0, p + i0 * p_stride, p_stride, m, &out, at(theta, i0), 1);
            for (std::size_t k = bad_from; k < bad.size(); ++k)
                for (double* o : {eta, nu, radius, ratio, theta})
                    if (o) o[bad[k].row] = nan;
        }

        if (!ill_posed.empty()) granvisc::capi::warn(ill_posed);
        for (const std::string& w : el::batch_warnings("tensors", bad, run, n, index_place)) granvisc::capi::warn(w);
    });
}
