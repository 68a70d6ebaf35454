// granvisc foam: the viscosity plug-in's sources, embedded into the binary at build time.
//
// The files are real sources in the repository (lib/foam/plugin/: the viscosityModel classes,
// Make/files, Make/options) plus granvisc's header-only rheology kernel
// (lib/rheology/include/granvisc/rheology/*.hpp), which the plug-in includes as it is. The
// build turns them into string literals (cmake/embed.cmake); the case writer writes them into
// the case's plugin/ folder, so that a case is self-contained: plugin/Make/..., plugin/*.H,
// plugin/*.C, plugin/include/granvisc/rheology/*.hpp.
#pragma once

#include <cstddef>

namespace granvisc::foam {

struct EmbeddedFile {
    const char* path;  ///< path inside the case's plugin/ folder, e.g. "Make/files"
    const char* text;  ///< the file's content, byte for byte
};

/// The embedded files and their number.
const EmbeddedFile* plugin_files();
std::size_t plugin_file_count();

}  // namespace granvisc::foam
