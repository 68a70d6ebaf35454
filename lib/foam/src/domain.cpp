// granvisc foam: the domains' names and the slope scene's defaults and checks (domain.hpp).
#include "granvisc/foam/domain.hpp"

#include <stdexcept>

#include "format.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::foam {

using detail::num;

const rheology::NameTable<Domain>& name_table(Domain) {
    static const rheology::NameTable<Domain> t{
        "openfoam domain", {{Domain::wedge, "wedge"}, {Domain::quarter, "quarter"}, {Domain::slope, "slope"}}};
    return t;
}

const rheology::NameTable<ColumnShape>& name_table(ColumnShape) {
    static const rheology::NameTable<ColumnShape> t{"column",
                                                    {{ColumnShape::cylinder, "cylinder"}, {ColumnShape::box, "box"}}};
    return t;
}

SlopeScene resolve_slope(const SlopeScene& s, double r0) {
    SlopeScene r = s;
    if (r.column == ColumnShape::box && r.column_width == 0) r.column_width = 2.0 * r0;
    if (r.column_x == 0) r.column_x = 1.5 * r0;
    if (r.length == 0) r.length = r.column_x + 4.5 * r0;
    if (r.half_width == 0) r.half_width = r.column == ColumnShape::box ? r.column_width : 2.0 * r0;
    return r;
}

void validate(const SlopeScene& s, double r0) {
    auto require = [](bool ok, const std::string& what) {
        if (!ok) throw std::invalid_argument(what);
    };
    require(std::isfinite(s.slope) && s.slope >= 0 && s.slope < max_slope,
            "geometry.slope_deg = " + num(s.slope * 180.0 / rheology::pi) + " deg: expected a slope in [0, 45) deg");
    const double half_across = s.column == ColumnShape::box ? 0.5 * s.column_width : r0;
    if (s.column == ColumnShape::box)
        require(std::isfinite(s.column_width) && s.column_width > 0,
                "geometry.column_width = " + num(s.column_width) + " m: expected > 0 m");
    require(std::isfinite(s.column_x) && s.column_x > r0,
            "geometry.column_x = " + num(s.column_x) + " m: expected > r0 = " + num(r0) +
                " m (the column inside the domain, clear of the upslope wall)");
    require(std::isfinite(s.length) && s.length > s.column_x + r0,
            "geometry.domain_x = " + num(s.length) + " m: expected > column_x + r0 = " + num(s.column_x + r0) + " m");
    require(std::isfinite(s.half_width) && s.half_width > half_across,
            "geometry.domain_y = " + num(s.half_width) + " m: expected > the column's half width " + num(half_across) +
                " m (the domain's half width across the slope)");
}

}  // namespace granvisc::foam
