# granvisc::collapse - the description of an axisymmetric collapse, shared by granvisc::axisym
# and granvisc::foam (header-only).
add_library(granvisc_collapse INTERFACE)
target_include_directories(granvisc_collapse INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_collapse INTERFACE granvisc::rheology)
add_library(granvisc::collapse ALIAS granvisc_collapse)

# granvisc::collapse_sweep - the aspect-ratio sweep on granvisc::axisym's collapse run, with its
# report (text, JSON) and figure (SVG).
add_library(granvisc_collapse_sweep STATIC src/aspect_sweep.cpp src/aspect_sweep_report.cpp)
target_include_directories(granvisc_collapse_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_collapse_sweep
  PUBLIC granvisc::collapse granvisc::axisym nlohmann_json::nlohmann_json
  PRIVATE granvisc::plot granvisc::scene granvisc::warnings Threads::Threads)
add_library(granvisc::collapse_sweep ALIAS granvisc_collapse_sweep)
