// granvisc rheology kernel: a parameter declared once, next to its field.
//
// One row type for every value a user sets, in every layer: the kernel's material
// (material.hpp), the layer's and the collapse's geometry, the solvers' numerics, the effects,
// the outputs. A row is bound to one field of one instance, as deal.II's
// ParameterHandler::add_parameter("name", member, "help") binds it, so its default is the
// field's value when it is declared; it holds the name, the unit and the range of the value as
// the user types it (degrees for an angle the field holds in radians), a one-line help, the
// group the --help lists it under, and the names a text value may take. From it the layers
// above derive the scene key ("material.phi_deg": the section, the name, _deg for degrees), the
// command-line flag, the range check (check_range), the --scene-keys table, the unit a JSON
// document records and the completion; a struct's validate() checks its rows' ranges here.
#ifndef GRANVISC_RHEOLOGY_PARAMETER_HPP
#define GRANVISC_RHEOLOGY_PARAMETER_HPP

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "constants.hpp"
#include "names.hpp"

namespace granvisc {
namespace rheology {

/// The --help sections, in their order.
enum class ParamGroup { geometry, material, numerics, effects, output, openfoam, sweep };

inline const char* group_title(ParamGroup g) {
    switch (g) {
        case ParamGroup::geometry: return "Geometry";
        case ParamGroup::material: return "Material";
        case ParamGroup::numerics: return "Numerics";
        case ParamGroup::effects: return "Effects";
        case ParamGroup::output: return "Output";
        case ParamGroup::openfoam: return "OpenFOAM case (--openfoam DIR)";
        case ParamGroup::sweep: return "Aspect-ratio sweep (--sweep-aspect)";
    }
    return "";
}

/// What a row's value is.
enum class ParamKind { number, integer, boolean, text, numbers, names };

/// A row's value as the user types it (degrees for an angle); which member holds it follows
/// from the kind. null: not given (a row whose default is null).
struct ParamValue {
    bool null = false;
    double number = 0;  ///< number, integer (whole), boolean (0 or 1)
    std::string text;
    std::vector<double> numbers;
    std::vector<std::string> names;
};

/// One declared parameter, bound to its field.
struct Parameter {
    std::string name;     ///< the name in messages and in the scene key: "phi", "mu_s", "h0"
    std::string section;  ///< the scene section when it is not the group's (sweep keys sit in three)
    std::string unit;     ///< of the typed value: "deg", "kg/m^3", "" (dimensionless)
    std::string help;     ///< one line: meaning, and reference where it has one
    ParamGroup group = ParamGroup::material;
    ParamKind kind = ParamKind::number;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;       ///< exclusive bounds (numbers, integers, each list item)
    bool degrees = false;                        ///< typed in degrees, held in radians
    bool nullable = false;                       ///< its default is null: the field is set only where given
    bool zero_unset = false;                     ///< a 0 in the field means "not given" (the kernel's optional fields)
    std::vector<std::string> choices;            ///< the names a text (each of a list) may take; empty: any
    std::string flag;                            ///< the command-line flag, where it is not "--" + the key's name
    std::vector<std::string> old_flags;          ///< earlier spellings of the flag, still accepted
    std::function<ParamValue()> get;             ///< the field's value, typed
    std::function<void(const ParamValue&)> set;  ///< the field from a typed value
    ParamValue default_value;                    ///< the field's value when declared (null when nullable)

    // Settings, chained after a builder below: number("rho", v.rho, "kg/m^3", "...").range(...)
    Parameter& range(double l, double h, bool l_open = false, bool h_open = false) {
        lo = l;
        hi = h;
        lo_open = l_open;
        hi_open = h_open;
        return *this;
    }
    Parameter& in(ParamGroup g, std::string sec = "") {
        group = g;
        section = std::move(sec);
        return *this;
    }
    Parameter& optional() {  ///< the default is null: not set unless given
        nullable = true;
        default_value = ParamValue();
        default_value.null = true;
        return *this;
    }
    Parameter& unset_when_zero() {  ///< optional, and a 0 in the field means "not given"
        zero_unset = true;
        return optional();
    }
    Parameter& named_by(std::string f, std::vector<std::string> old = {}) {
        flag = std::move(f);
        old_flags = std::move(old);
        return *this;
    }
    Parameter& also(std::vector<std::string> old) {  ///< earlier flags, still accepted
        old_flags = std::move(old);
        return *this;
    }
    Parameter& one_of(std::vector<std::string> names) {
        choices = std::move(names);
        return *this;
    }
    /// The typed number of the field (numbers, integers, booleans).
    double typed() const { return get().number; }
};

namespace detail {
inline ParamValue number_value(double x) {
    ParamValue v;
    v.number = x;
    return v;
}
/// A row of `kind` read and written through get and set; its default is get() now.
template <class Get, class Set>
Parameter bound(std::string name, std::string unit, std::string help, ParamKind kind, Get get, Set set) {
    Parameter p;
    p.name = std::move(name);
    p.unit = std::move(unit);
    p.help = std::move(help);
    p.kind = kind;
    p.get = get;
    p.set = set;
    p.default_value = p.get();
    return p;
}
/// The member `part` of a ParamValue (text, numbers, names) as the field's value.
template <class T>
Parameter bound_member(std::string name, std::string unit, std::string help, ParamKind kind, T& field,
                       T ParamValue::*part) {
    return bound(
        std::move(name), std::move(unit), std::move(help), kind,
        [&field, part] {
            ParamValue v;
            v.*part = field;
            return v;
        },
        [&field, part](const ParamValue& v) { field = v.*part; });
}
}  // namespace detail

/// Builders: one row bound to `field`, its default the field's value now.
inline Parameter number(std::string name, double& field, std::string unit, std::string help) {
    return detail::bound(
        std::move(name), std::move(unit), std::move(help), ParamKind::number,
        [&field] { return detail::number_value(field); }, [&field](const ParamValue& v) { field = v.number; });
}
/// An angle: typed in degrees, held in radians.
inline Parameter angle(std::string name, double& field_rad, std::string help) {
    Parameter p = detail::bound(
        std::move(name), "deg", std::move(help), ParamKind::number,
        [&field_rad] { return detail::number_value(field_rad * 180.0 / pi); },
        [&field_rad](const ParamValue& v) { field_rad = v.number * pi / 180.0; });
    p.degrees = true;
    return p;
}
template <class Int>
Parameter integer(std::string name, Int& field, std::string help) {
    return detail::bound(
        std::move(name), "", std::move(help), ParamKind::integer,
        [&field] { return detail::number_value(static_cast<double>(field)); },
        [&field](const ParamValue& v) { field = static_cast<Int>(v.number); });
}
inline Parameter boolean(std::string name, bool& field, std::string help) {
    return detail::bound(
        std::move(name), "", std::move(help), ParamKind::boolean,
        [&field] { return detail::number_value(field ? 1.0 : 0.0); },
        [&field](const ParamValue& v) { field = v.number != 0; });
}
inline Parameter text(std::string name, std::string& field, std::string help, std::vector<std::string> choices = {}) {
    Parameter p = detail::bound_member(std::move(name), "", std::move(help), ParamKind::text, field, &ParamValue::text);
    p.choices = std::move(choices);
    return p;
}
/// A name bound to an enum through its two conversions.
template <class E, class ToName, class FromName>
Parameter choice(std::string name, E& field, std::vector<std::string> choices, ToName to_name, FromName from_name,
                 std::string help) {
    Parameter p = detail::bound(
        std::move(name), "", std::move(help), ParamKind::text,
        [&field, to_name] {
            ParamValue v;
            v.text = to_name(field);
            return v;
        },
        [&field, from_name](const ParamValue& v) { field = from_name(v.text); });
    p.choices = std::move(choices);
    return p;
}
/// A name bound to an enum through its name table (names.hpp).
template <class E>
Parameter choice(std::string name, E& field, std::string help) {
    return choice(
        std::move(name), field, names_of<E>(), [](E e) { return std::string(name_of(e)); },
        [](const std::string& s) { return from_name<E>(s); }, std::move(help));
}
inline Parameter numbers(std::string name, std::vector<double>& field, std::string unit, std::string help) {
    return detail::bound_member(std::move(name), std::move(unit), std::move(help), ParamKind::numbers, field,
                                &ParamValue::numbers);
}
inline Parameter names(std::string name, std::vector<std::string>& field, std::vector<std::string> choices,
                       std::string help) {
    Parameter p =
        detail::bound_member(std::move(name), "", std::move(help), ParamKind::names, field, &ParamValue::names);
    p.choices = std::move(choices);
    return p;
}

/// The range as tables and messages show it: "(0, 90)", "[0.01, 30000]", "> 0".
inline std::string range_text(const Parameter& p) {
    std::ostringstream o;
    o.precision(6);
    const bool lo = std::isfinite(p.lo), hi = std::isfinite(p.hi);
    if (lo && hi) o << (p.lo_open ? "(" : "[") << p.lo << ", " << p.hi << (p.hi_open ? ")" : "]");
    else if (lo) o << (p.lo_open ? "> " : ">= ") << p.lo;
    else if (hi) o << (p.hi_open ? "< " : "<= ") << p.hi;
    return o.str();
}

inline bool in_range(const Parameter& p, double typed) {
    return std::isfinite(typed) && (p.lo_open ? typed > p.lo : typed >= p.lo) &&
           (p.hi_open ? typed < p.hi : typed <= p.hi);
}

/// A value out of its declared range: which parameter, and the value as typed.
struct ParameterError : std::invalid_argument {
    ParameterError(std::string parameter, double typed, const std::string& what)
        : std::invalid_argument(what), name(std::move(parameter)), value(typed) {}
    std::string name;  ///< the parameter's name: "mu_s"
    double value;
};

/// Throws ParameterError ("mu_s = 1.5: expected in (0, 1)") unless `typed` is in p's range.
inline void check_range(const Parameter& p, double typed) {
    if (in_range(p, typed)) return;
    std::ostringstream o;
    o.precision(12);
    const std::string unit = p.unit.empty() ? std::string() : " " + p.unit;
    const bool interval = std::isfinite(p.lo) && std::isfinite(p.hi);
    o << p.name << " = " << typed << unit << ": expected " << (interval ? "in " : "") << range_text(p) << unit;
    throw ParameterError(p.name, typed, o.str());
}

/// Every declared range of the rows of numbers (each item of a list; a field at 0 that means
/// "not given" is skipped).
inline void check_ranges(const std::vector<Parameter>& rows) {
    for (const Parameter& p : rows) {
        if (p.kind == ParamKind::numbers) {
            for (double x : p.get().numbers) check_range(p, x);
            continue;
        }
        if (p.kind != ParamKind::number && p.kind != ParamKind::integer) continue;
        const double typed = p.typed();
        if (p.zero_unset && typed == 0.0) continue;
        check_range(p, typed);
    }
}

/// The rows of `rows` named, in that order (a name no row has is a programming error:
/// std::logic_error).
inline std::vector<Parameter> select_parameters(std::vector<Parameter> rows, const std::vector<std::string>& names) {
    std::vector<Parameter> out;
    for (const std::string& n : names) {
        bool found = false;
        for (Parameter& p : rows)
            if (p.name == n) {
                out.push_back(std::move(p));
                found = true;
                break;
            }
        if (!found) throw std::logic_error("no parameter " + n + " is declared");
    }
    return out;
}

/// The row named `name`; null when there is none.
inline const Parameter* find_parameter(const std::vector<Parameter>& rows, const std::string& name) {
    for (const Parameter& p : rows)
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace rheology
}  // namespace granvisc

#endif
