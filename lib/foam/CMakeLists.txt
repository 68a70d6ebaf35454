# granvisc::foam - the OpenFOAM case writer for collapse cases and its report (JSON, text), and the viscosity plug-in's
# sources (plugin/, compiled by wmake, not by CMake) embedded into the library at build time.
set(GRANVISC_FOAM_PLUGIN_FILES
  Make/files Make/options
  granularViscosity.H granularViscosity.C granularCoeffs.H
  granularModels.C
  granularDiagnostics.H granularDiagnostics.C)
set(kernel_dir ${PROJECT_SOURCE_DIR}/lib/rheology/include/granvisc/rheology)
file(GLOB kernel_headers CONFIGURE_DEPENDS RELATIVE ${kernel_dir} ${kernel_dir}/*.hpp)

set(manifest "")
set(embedded_sources "")
foreach(f IN LISTS GRANVISC_FOAM_PLUGIN_FILES)
  string(APPEND manifest "${f}|${CMAKE_CURRENT_SOURCE_DIR}/plugin/${f}\n")
  list(APPEND embedded_sources ${CMAKE_CURRENT_SOURCE_DIR}/plugin/${f})
endforeach()
foreach(f IN LISTS kernel_headers)
  string(APPEND manifest "include/granvisc/rheology/${f}|${kernel_dir}/${f}\n")
  list(APPEND embedded_sources ${kernel_dir}/${f})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/plugin_manifest.txt CONTENT "${manifest}")

add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/plugin_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DMANIFEST=${CMAKE_CURRENT_BINARY_DIR}/plugin_manifest.txt
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/plugin_sources.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${embedded_sources} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
          ${CMAKE_CURRENT_BINARY_DIR}/plugin_manifest.txt
  COMMENT "Embedding the OpenFOAM plug-in sources"
  VERBATIM)

add_library(granvisc_foam STATIC
  src/options.cpp src/domain.cpp src/wedge.cpp src/box.cpp src/system_dicts.cpp src/constant_dicts.cpp src/fields.cpp
  src/scripts.cpp src/case_writer.cpp src/case_report.cpp src/inputs.cpp ${CMAKE_CURRENT_BINARY_DIR}/plugin_sources.cpp)
target_include_directories(granvisc_foam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/plugin)
target_link_libraries(granvisc_foam PUBLIC granvisc::collapse_case granvisc::rheology granvisc::io nlohmann_json::nlohmann_json
                      PRIVATE granvisc::warnings)
add_library(granvisc::foam ALIAS granvisc_foam)
