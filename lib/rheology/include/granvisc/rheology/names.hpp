// granvisc rheology kernel: one name table per enum.
//
// An enum that a user names (a solver's scheme, a domain, a shape) declares its table once,
// beside it: `const NameTable<E>& name_table(E)`, found by argument-dependent lookup, each
// enumerator with its name in the order the choices are listed. From that table come
// name_of(e) (its name in reports and messages), from_name<E>(s) (the inverse, refusing an
// unknown name with the list of known ones, in the words of every refusal:
// unknown_name_message), names_of<E>() (the scene key's choices, the completion). The
// registries of the yield surfaces and friction laws (registry.hpp) are such tables with more
// columns.
#ifndef GRANVISC_RHEOLOGY_NAMES_HPP
#define GRANVISC_RHEOLOGY_NAMES_HPP

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace granvisc {
namespace rheology {

/// "a, b, c": a list of names for messages and help texts.
inline std::string join_names(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
    return s;
}

/// The one wording of an unknown name: "unknown yield surface 'xx' (known: dp, mc, mn)".
inline std::string unknown_name_message(const std::string& kind, const std::string& name,
                                        const std::vector<std::string>& known) {
    return "unknown " + kind + " '" + name + "' (known: " + join_names(known) + ")";
}

/// An enum's names: what they are called in a refusal ("linear solver") and each enumerator
/// with its name.
template <class E>
struct NameTable {
    const char* kind;
    std::vector<std::pair<E, const char*>> entries;
};

/// The name of e (every enumerator is in its table; one that is not is a programming error).
template <class E>
const char* name_of(E e) {
    for (const auto& x : name_table(e).entries)
        if (x.first == e) return x.second;
    throw std::logic_error(std::string(name_table(e).kind) + " " + std::to_string(static_cast<int>(e)) +
                           " has no name");
}

/// The names of E, in its table's order.
template <class E>
std::vector<std::string> names_of() {
    std::vector<std::string> out;
    for (const auto& x : name_table(E{}).entries) out.push_back(x.second);
    return out;
}

/// The enumerator named s; std::invalid_argument naming the known ones otherwise.
template <class E>
E from_name(const std::string& s) {
    const NameTable<E>& t = name_table(E{});
    for (const auto& x : t.entries)
        if (s == x.second) return x.first;
    throw std::invalid_argument(unknown_name_message(t.kind, s, names_of<E>()));
}

}  // namespace rheology
}  // namespace granvisc

#endif
