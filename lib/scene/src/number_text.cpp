#include "granvisc/scene/number_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace granvisc::scene {

namespace {

/// Length of the decimal number at the start of s (0: none).
std::size_t decimal_length(std::string_view s) {
    std::size_t i = 0, digits = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return 0;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        std::size_t j = i + 1, exp_digits = 0;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j, ++exp_digits;
        if (exp_digits == 0) return 0;
        i = j;
    }
    return i;
}

/// True when the decimal text has a non-zero digit in its mantissa.
bool nonzero_mantissa(std::string_view s) {
    for (char c : s) {
        if (c == 'e' || c == 'E') break;
        if (c >= '1' && c <= '9') return true;
    }
    return false;
}

NumberText decimal(std::string_view s) {
    NumberText r;
    const std::string text(s);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) {
        r.why = "is not a number";
        return r;
    }
    if (std::isinf(v)) {
        r.why = "is out of range: expected a finite number (magnitude below 1.8e308)";
        return r;
    }
    if (v == 0 && nonzero_mantissa(s)) {
        r.why = "is too small to be represented (magnitude below 4.9e-324): expected 0 or a larger value";
        return r;
    }
    r.ok = true;
    r.value = v;
    return r;
}

}  // namespace

NumberText parse_number_text(std::string_view s, bool allow_fraction) {
    NumberText r;
    const std::size_t n = decimal_length(s);
    if (n == 0) {
        r.why = "is not a number";
        return r;
    }
    if (n == s.size()) return decimal(s);
    if (!allow_fraction || s[n] != '/') {
        r.why = "is not a number";
        return r;
    }
    const std::string_view den = s.substr(n + 1);
    if (den.empty() || decimal_length(den) != den.size()) {
        r.why = "is not a number";
        return r;
    }
    const NumberText a = decimal(s.substr(0, n)), b = decimal(den);
    if (!a.ok) return a;
    if (!b.ok) return b;
    if (b.value == 0) {
        r.why = "divides by zero";
        return r;
    }
    const double v = a.value / b.value;
    if (!std::isfinite(v)) {
        r.why = "is out of range: expected a finite number (magnitude below 1.8e308)";
        return r;
    }
    if (v == 0 && a.value != 0) {
        r.why = "is too small to be represented (magnitude below 4.9e-324): expected 0 or a larger value";
        return r;
    }
    r.ok = true;
    r.value = v;
    return r;
}

}  // namespace granvisc::scene
