# granvisc::collapse_case - the description of an axisymmetric collapse (case.hpp: geometry,
# sand, air, numerics, presets), shared by the study below and granvisc::foam (header-only).
add_library(granvisc_collapse_case INTERFACE)
target_include_directories(granvisc_collapse_case INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_collapse_case INTERFACE granvisc::rheology)
add_library(granvisc::collapse_case ALIAS granvisc_collapse_case)

# granvisc::collapse - the collapse study on granvisc::axisym's solver: one run with its schedule
# of outputs (run), the study of several models with its document and folder (study), auto's
# pilot (pilot), the report (JSON, text), tables (CSV, JSON), figures (SVG) and field files (VTK)
# of the runs, and the aspect-ratio sweep with its report and figure.
add_library(granvisc_collapse STATIC
  src/run.cpp
  src/study.cpp
  src/restart.cpp
  src/inputs.cpp
  src/pilot.cpp
  src/report.cpp
  src/tables.cpp
  src/figures.cpp
  src/field_files.cpp
  src/aspect_sweep.cpp
  src/aspect_pool.cpp
  src/aspect_analysis.cpp
  src/aspect_sweep_report.cpp
)
target_include_directories(granvisc_collapse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_collapse
  PUBLIC granvisc::collapse_case granvisc::axisym granvisc::scene granvisc::io nlohmann_json::nlohmann_json
  PRIVATE granvisc::plot granvisc::warnings Threads::Threads)
add_library(granvisc::collapse ALIAS granvisc_collapse)
