// The figure of `granvisc shallow --svg`: max|theta| against eps, one series per surface.
#include "shallow_figure.hpp"

#include <algorithm>
#include <cmath>

#include "cli_common.hpp"
#include "granvisc/plot/svg.hpp"

namespace granvisc::app {

namespace {
namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;
constexpr double deg = rh::pi / 180.0;
}  // namespace

std::string lode_svg(const shallow::SweepResult& res, const shallow::SweepParams& sweep, double shallow_eps_max) {
    const double tol = sweep.tol;
    plot::Figure fig;
    fig.title = "Lode angle against shallowness: max|theta| ~ eps^s";
    fig.x = plot::Axis{"epsilon = H / L", true, {}, {}};
    fig.y = plot::Axis{"max |theta| over the flowing region [deg]", true, {}, {}};
    fig.legend_place = plot::LegendPlace::inside_top_left;
    fig.notes.push_back((std::isfinite(res.lode_exponent)
                             ? "fitted s = " + fmt(res.lode_exponent, 3) + " (Drucker-Prager, eps <= "
                             : "s not fitted (fewer than two Drucker-Prager runs with eps <= ") +
                        fmt(sweep.fit_eps_max, 3) + "); eq. 45: the small-angle form of eq. 44, theta ~ eps");
    // Each surface its own colour, marker shape and line style: where the surfaces agree (small
    // eps) the hollow markers lie on each other and all stay visible.
    struct Look {
        const char* colour;
        plot::Marker marker;
        plot::Dash dash;
        double width;
    };
    auto look = [](rh::Surface m) -> Look {
        switch (m) {
            case rh::Surface::drucker_prager: return {"#0072B2", plot::Marker::circle, plot::Dash::solid, 2.4};
            case rh::Surface::mohr_coulomb: return {"#D55E00", plot::Marker::square, plot::Dash::dashed, 1.8};
            case rh::Surface::matsuoka_nakai: return {"#009E73", plot::Marker::triangle, plot::Dash::dotted, 1.8};
            default: return {"#555555", plot::Marker::diamond, plot::Dash::dash_dot, 1.5};
        }
    };
    double eps_hi = 0;
    for (const auto& r : res.runs) eps_hi = std::max(eps_hi, r.eps);
    if (eps_hi > shallow_eps_max) {
        plot::Span not_shallow;
        not_shallow.x0 = shallow_eps_max;
        not_shallow.x1 = 1e300;
        not_shallow.label = "eps > " + fmt(shallow_eps_max, 3) + ": shallowness assumption violated";
        fig.spans.push_back(not_shallow);
    } else {
        fig.notes.push_back(
            "every eps of the sweep within the shallowness assumption (eps <= " + fmt(shallow_eps_max, 3) + ")");
    }
    if (std::isfinite(res.eps_threshold)) {
        plot::Rule matters;
        matters.at = res.eps_threshold;
        matters.label = "eps = " + fmt(res.eps_threshold, 3) + ": from here MC or MN differ from DP by > " +
                        fmt(100 * tol, 3) + "%";
        matters.color = "#CC79A7";
        matters.dash = plot::Dash::dash_dot;
        fig.rules.push_back(matters);
    } else {
        fig.notes.push_back("MC and MN within " + fmt(100 * tol, 3) + "% of DP at every eps of the sweep (up to " +
                            fmt(eps_hi, 3) + ")");
    }
    for (auto m : sweep.models) {
        plot::Series s;
        s.label = rh::long_name(m);
        s.color = look(m).colour;
        s.marker = look(m).marker;
        s.dash = look(m).dash;
        s.width = look(m).width;
        for (const auto& r : res.runs)
            if (r.model == m && r.error.empty() && r.result.lode_max > 0) {
                s.x.push_back(r.eps);
                s.y.push_back(r.result.lode_max / deg);
            }
        fig.series.push_back(s);
    }
    plot::Series e45;
    e45.label = "eq. 45 estimate (DP)";
    e45.color = "#000000";
    e45.dash = plot::Dash::long_dash;
    e45.width = 1.2;
    for (const auto& r : res.runs)
        if (r.model == rh::Surface::drucker_prager && r.error.empty() && std::fabs(r.result.lode_eq45_at_max) > 0) {
            e45.x.push_back(r.eps);
            e45.y.push_back(std::fabs(r.result.lode_eq45_at_max) / deg);
        }
    fig.series.push_back(e45);
    plot::Rule bound;
    bound.vertical = false;
    bound.at = 30;
    bound.label = "|theta| <= 30 deg, the bound (TXC, TXE)";
    bound.color = "#444444";
    bound.dash = plot::Dash::dashed;
    bound.width = 1.2;
    fig.rules.push_back(bound);
    return plot::to_svg(fig);
}

}  // namespace granvisc::app
