# granvisc::axisym - the bundled axisymmetric two-phase finite-volume module (paper section 4):
# grid, volume fraction, properties, implicit momentum, projection, multigrid-preconditioned CG,
# diagnostics and writers, the collapse run driver, its report (JSON, text), tables (CSV, JSON) and
# figures (SVG), and its auto pilot. OpenMP for the hot loops (parallel.hpp).
add_library(granvisc_axisym STATIC
  src/parallel.cpp
  src/sparse.cpp
  src/linear_solver.cpp
  src/multigrid.cpp
  src/vof.cpp
  src/properties.cpp
  src/advection.cpp
  src/momentum_transport.cpp
  src/momentum.cpp
  src/projection.cpp
  src/solver.cpp
  src/diagnostics.cpp
  src/vtk.cpp
  src/vti.cpp
  src/collapse_run.cpp
  src/collapse_report.cpp
  src/collapse_tables.cpp
  src/collapse_figures.cpp
  src/collapse_auto.cpp
  src/collapse_fields.cpp
)
target_include_directories(granvisc_axisym PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_axisym
  PUBLIC granvisc::rheology granvisc::collapse granvisc::scene granvisc::io nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX granvisc::warnings granvisc::plot)
add_library(granvisc::axisym ALIAS granvisc_axisym)
