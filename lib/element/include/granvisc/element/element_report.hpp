// granvisc element: the report of the element test - one tensor, Table 1's rows, the Lode-angle
// sweep - as JSON (the caller adds provenance and the scene) and as the text `granvisc element`
// prints.
//
// Angles in degrees (_deg keys, [deg] columns), stresses relative to p, the norm
// ||A|| = sqrt(tr(A^2)/2) (eq. 8). A value that is infinite or undefined (eta at rest,
// Barodesy's eta) is null in JSON and "-" in the text tables.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "granvisc/element/element.hpp"
#include "granvisc/element/element_scene.hpp"
#include "granvisc/io/record.hpp"

namespace granvisc::element {

/// A symmetric tensor as three rows of three numbers.
nlohmann::json sym_json(const rheology::Sym3& a);

/// One tensor: its invariants and Lode angle [deg], phi [deg], p, at rest, one entry per model;
/// auto's choice under "auto" when given (element_auto.hpp); every number with its unit.
io::Record report_json(const Report& r, const std::optional<io::Record>& choice = std::nullopt);

/// One tensor as text: D and its invariants, the case, the table of models, each stress tensor,
/// and auto's choice when given.
std::string report_text(const Report& r, const Setup& s, const std::optional<io::Record>& choice = std::nullopt);

/// Table 1 of the paper as text, one block of rows per tensor (rows: non-empty).
std::string table1_text(const std::vector<Report>& rows);

/// The Lode-angle sweep: theta [deg] and ||T_dev||/p per model of s.models (null where not finite).
io::Record lode_sweep_json(const std::vector<SweepPoint>& sweep, const Setup& s);

/// The Lode-angle sweep as a text table, one column per model.
std::string lode_sweep_text(const std::vector<SweepPoint>& sweep, const Setup& s);

/// The effects of a request: the models and MN calibration as the scene gives them, the
/// friction law, the cap, and I_1^N for the regularised mu(I).
io::Record effects_json(const Request& rq, const nlohmann::json& scene);

}  // namespace granvisc::element
