// granvisc I/O: what every JSON document and output folder records about itself - the version
// and git commit of the build, the unit of every number (a "units" object: JSON path -> unit,
// "[]" for every element of an array, "1" dimensionless, "count" a count: the units the writer
// gave where it wrote each number, io::Record), the resolved scene - and numbers without the
// noise of binary arithmetic (io::denoise). The command line (--json, summary.json) and the C
// interface (granvisc_run) give the same documents; each document's schema is
// app/schemas/<document>.schema.json, <document> the name it records in "document".
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "granvisc/io/record.hpp"

namespace granvisc::io {

/// {"version": "0.1.0", "commit": "<git describe --always --dirty at configure time>"}; the
/// commit is "unknown (not a git checkout)" for a build from a source archive.
nlohmann::json provenance();

/// `doc` with "granvisc" (provenance), "document" (its name: "element", "element-batch",
/// "shallow-1d", "shallow-quasi2d", "shallow-profiles", "collapse", "collapse-case", "collapse-openfoam",
/// "collapse-sweep"), "units" and, when given, "scene" added, every number denoised: what a
/// subcommand prints with --json or writes as summary.json.
nlohmann::json described(const Record& doc, const std::string& document, const nlohmann::json& scene = nullptr);

}  // namespace granvisc::io
