# The granvisc command: one file per subcommand (options struct, setup_x, run_x), no physics.
add_executable(granvisc
  main.cpp
  cli_common.cpp
  element.cpp
  element_batch.cpp
  element_figure.cpp
  scene_cli.cpp
  scene_binder.cpp
)
target_link_libraries(granvisc PRIVATE
  granvisc::rheology granvisc::element granvisc::plot granvisc::io
  CLI11::CLI11 nlohmann_json::nlohmann_json granvisc::warnings)
target_compile_definitions(granvisc PRIVATE GRANVISC_VERSION="${PROJECT_VERSION}")
target_sources(granvisc PRIVATE collapse.cpp collapse_figures.cpp)
target_link_libraries(granvisc PRIVATE granvisc::axisym)
target_link_libraries(granvisc PRIVATE granvisc::foam)
target_sources(granvisc PRIVATE shallow.cpp)
target_link_libraries(granvisc PRIVATE granvisc::solver1d)
