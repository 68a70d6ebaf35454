// granvisc C interface: granvisc_element - the element test (lib/element) of many tensors, each
// as `granvisc element --tensor ... --p ... --json` evaluates it: the scene resolved with the
// tensor and its p as the command line resolves its flags (element::parameters), the request
// checked, auto applied, the record of element::report_json with the effects. The warnings of
// the tensors are grouped: one per kind (the warning's words with its numbers left out), naming
// the first tensor of that kind and how many more share it; each record keeps its own.
#include <cctype>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "capi_state.hpp"
#include "granvisc/element/element.hpp"
#include "granvisc/element/element_auto.hpp"
#include "granvisc/element/element_report.hpp"
#include "granvisc/element/element_scene.hpp"
#include "granvisc/rheology/well_posedness.hpp"

namespace el = granvisc::element;
namespace rh = granvisc::rheology;
namespace sc = granvisc::scene;
using nlohmann::json;

namespace {

/// A warning's kind: its words with every number replaced by '#' ("the tensor has trace # 1/s:
/// projected onto its deviator ..."). A number starts at a digit (or a sign or point before one)
/// that does not continue a name (the 2 of "I2" does).
std::string warning_kind(const std::string& w) {
    std::string out;
    for (std::size_t i = 0; i < w.size();) {
        const bool after_name = i > 0 && (std::isalnum(static_cast<unsigned char>(w[i - 1])) || w[i - 1] == '_');
        std::size_t j = i;
        if (!after_name && (w[j] == '-' || w[j] == '+')) ++j;
        if (!after_name && j < w.size() &&
            (std::isdigit(static_cast<unsigned char>(w[j])) ||
             (w[j] == '.' && j + 1 < w.size() && std::isdigit(static_cast<unsigned char>(w[j + 1]))))) {
            while (j < w.size() && (std::isdigit(static_cast<unsigned char>(w[j])) || w[j] == '.')) ++j;
            if (j < w.size() && (w[j] == 'e' || w[j] == 'E')) {
                std::size_t k = j + 1;
                if (k < w.size() && (w[k] == '-' || w[k] == '+')) ++k;
                if (k < w.size() && std::isdigit(static_cast<unsigned char>(w[k]))) {
                    while (k < w.size() && std::isdigit(static_cast<unsigned char>(w[k]))) ++k;
                    j = k;
                }
            }
            out += '#';
            i = j;
            continue;
        }
        out += w[i++];
    }
    return out;
}

/// One warning per kind over the tensors' warnings (`per_tensor[i]`); a single tensor's as they are.
std::vector<std::string> grouped(const std::vector<std::vector<std::string>>& per_tensor) {
    if (per_tensor.size() == 1) return per_tensor.front();
    struct Kind {
        std::size_t first = 0, count = 0;
        std::string text;
    };
    std::vector<std::string> order;
    std::map<std::string, Kind> kinds;
    for (std::size_t i = 0; i < per_tensor.size(); ++i)
        for (const std::string& w : per_tensor[i]) {
            const std::string k = warning_kind(w);
            auto [it, fresh] = kinds.try_emplace(k, Kind{i, 0, w});
            if (fresh) order.push_back(k);
            ++it->second.count;
        }
    std::vector<std::string> out;
    for (const std::string& k : order) {
        const Kind& x = kinds.at(k);
        std::string where = "tensor " + std::to_string(x.first);
        if (x.count > 1) where += " and " + std::to_string(x.count - 1) + " more";
        out.push_back(where + ": " + x.text);
    }
    return out;
}

/// The request of tensor i: the parameters, the tensor and its p resolved as the command line's flags.
el::Request request_for(const granvisc::capi::Overrides& params, const double* d, std::size_t components, double p,
                        json& scene) {
    el::Inputs in;
    const sc::Schema schema{"element", el::parameters(in)};
    json file = params.file;
    granvisc::capi::put(file, "geometry.tensor", std::vector<double>(d, d + components));
    granvisc::capi::put(file, "geometry.p", p);
    const sc::Resolution res = sc::resolve(schema, file, params.flags);
    scene = res.scene;
    el::Request rq = el::request(in, res);
    el::Setup check = rq.setup;  // "auto" alone: the surfaces are chosen per tensor
    if (check.models.empty()) check.models = {rh::Surface::drucker_prager};
    check.validate();
    return rq;
}

}  // namespace

extern "C" const char* granvisc_element(const granvisc_params* prm, size_t n, size_t components, const double* d,
                                        const double* p, size_t p_stride) {
    const int rc = granvisc::capi::guarded([&] {
        if (components != 6 && components != 9)
            throw std::invalid_argument("components = " + std::to_string(components) +
                                        ": expected 6 (Dxx Dyy Dzz Dxy Dxz Dyz) or 9 (row-major)");
        if (n > 0 && (!d || !p)) throw std::invalid_argument("d, p: NULL");
        el::Inputs defaults;
        const granvisc::capi::Overrides params =
            granvisc::capi::overrides(prm, sc::Schema{"element", el::parameters(defaults)});
        json records = json::array();
        std::vector<std::vector<std::string>> warnings;
        std::string ill_posed;
        for (std::size_t i = 0; i < n; ++i) {
            json scene;
            el::Request rq;
            try {
                rq = request_for(params, d + i * components, components, p[i * p_stride], scene);
            } catch (const std::exception& e) {
                if (n == 1) throw;
                throw std::invalid_argument("tensor " + std::to_string(i) + ": " + e.what());
            }
            if (i == 0) ill_posed = rh::low_branch_warning(rq.setup.viscosity.friction);
            const el::AutoEvaluation ev =
                el::evaluate_with_auto(rq, [&](const el::Setup& s) { return el::evaluate(rq.tensor, s); });
            granvisc::io::Record doc = el::report_json(ev.report, ev.choice);
            doc.put("effects", el::effects_json(rq, scene));
            doc.put("warnings", json(ev.report.warnings));
            records.push_back(doc.json());
            warnings.push_back(ev.report.warnings);
        }
        if (!ill_posed.empty()) granvisc::capi::warn(ill_posed);
        for (const std::string& w : grouped(warnings)) granvisc::capi::warn(w);
        granvisc::capi::state().text = records.dump();
    });
    return rc == 0 ? granvisc::capi::state().text.c_str() : nullptr;
}
