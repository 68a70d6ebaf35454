// granvisc scenes: the material keys, made from their one declaration (rheology/material.hpp).
//
// Every subcommand that reads material parameters takes its keys from here: the path, flag,
// unit, range and meaning come from the declaration, the default from the parameter struct the
// subcommand fills. The ranges are checked by the struct's validation (rheology::
// validate_ranges), once, and a refusal is worded as every scene refusal is: the key's path,
// the value as typed, what was expected.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/rheology/material.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::scene {

/// The scene key of a row of a parameter table with the material table's columns (rheology::
/// MaterialParam, collapse::CaseParam), with the default `def`: its range is shown and left to
/// the struct's validation (a material key's by check_material, another's by a Schema check).
template <class Param>
Key param_key(const Param& p, nlohmann::json def) {
    Key k = number_key(p.key, std::move(def), p.unit, p.help, p.flag, p.lo, p.hi, p.lo_open, p.hi_open);
    k.validated = true;
    return k;
}

/// The value of the key `path` of a resolved scene; null when it is absent or null.
const nlohmann::json* value_at(const nlohmann::json& resolved, const std::string& path);

/// The scene key of a declared parameter; its default is the field's value in `defaults` (null
/// for an optional parameter).
Key material_key(const rheology::MaterialParam& p, const rheology::ViscosityParams& defaults);

/// The declared parameter named `name` (field name, "phi", or scene key, "material.phi_deg").
/// Throws std::logic_error when there is none (a programming error).
const rheology::MaterialParam& material_param(const std::string& name);

/// Add the material keys named (every declared one, in the declaration's order, when `names` is
/// empty), with the defaults of `defaults`.
void add_material_keys(Schema& schema, const rheology::ViscosityParams& defaults,
                       const std::vector<std::string>& names = {});

/// Write the material keys' non-null values of a resolved scene into v (degrees into radians);
/// keys the scene does not have leave their fields alone.
void material_from_scene(const nlohmann::json& resolved, rheology::ViscosityParams& v);

/// The regularised mu(I)'s I_1^N when the resolved scene does not give material.i_1n: the lower
/// root of Barker & Gray's C(I) (rheology::well_posed_i1n), written into f.i_1n. Only when
/// mu_d > mu_s (otherwise rheology::validate refuses the pair, naming both values); other laws
/// are left alone. Throws SceneError ("material.i_1n: not given, and ...") when C(I) has no root.
void default_i1n(const nlohmann::json& resolved, rheology::FrictionParams& f);

/// The schema's material keys of a resolved scene through rheology::validate_ranges, then the
/// schema's other checks; a refusal becomes a SceneError with the key's path and the value as
/// typed (`typed`: path -> the flag's text). Called by resolve().
void check_material(const Schema& schema, const nlohmann::json& resolved,
                    const nlohmann::json& typed = nlohmann::json::object());

}  // namespace granvisc::scene
