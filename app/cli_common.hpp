// granvisc CLI: what every subcommand shares - exit codes, error types, output helpers.
//
// Exit codes: 0 success; 2 bad input (a usage error or a parameter out of range, reported
// before any computation); 1 a failed computation. Errors are one line on stderr, naming the
// value and what was expected; --json output goes to stdout and nothing else does.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/rheology/friction.hpp"

namespace granvisc::app {

/// Bad input: exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
/// A computation that failed (solver divergence, I/O): exit code 1.
struct ComputationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// parse() (a library's name parser, say), with its std::invalid_argument turned into a UsageError that names the flag.
template <class Parse>
auto parse_flag(const char* flag, Parse&& parse) {
    try {
        return parse();
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string(flag) + ": " + e.what());
    }
}

/// Warnings and progress go to stderr, prefixed "granvisc: warning: ".
void warn(const std::string& message);

/// A warning when the regularised mu(I)'s low-I branch is itself ill-posed (alpha_reg >= 2, say):
/// the run is allowed (a study of ill-posedness may want it), but not silently.
void warn_if_low_branch_ill_posed(const rheology::FrictionParams& f);

/// A double as text with `digits` significant digits (no trailing zeros in fixed notation).
std::string fmt(double value, int digits = 6);

/// JSON number, or null for a non-finite value (JSON has no inf or NaN).
nlohmann::json number_or_null(double v);

/// Print a JSON document on stdout (one document, newline-terminated).
void print_json(const nlohmann::json& doc);

/// True when stderr is a terminal (progress lines are shown only then).
bool stderr_is_terminal();

}  // namespace granvisc::app
