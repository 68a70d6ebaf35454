# solver1d: the inclined-layer DAE on SUNDIALS IDA (issue 3).
# granvisc::solver1d - 1D (Bagnold-verified) and quasi-2D (downslope-marching) modes, the
# epsilon-scaling analysis of the Lode angle, auto's choice of surface, and the report (JSON and
# text, returned as data: the caller prints).
add_library(granvisc_solver1d STATIC
  src/ida.cpp
  src/layer.cpp
  src/layer1d.cpp
  src/march.cpp
  src/quasi2d_stats.cpp
  src/transient.cpp
  src/sweep.cpp
  src/shallow_auto.cpp
  src/shallow_report.cpp
)
target_include_directories(granvisc_solver1d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_solver1d
  PUBLIC granvisc::rheology granvisc::scene nlohmann_json::nlohmann_json SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
         SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
         SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
         SUNDIALS::sunlinsolspgmr_shared
  PRIVATE granvisc::io granvisc::warnings Threads::Threads Eigen3::Eigen)
add_library(granvisc::solver1d ALIAS granvisc_solver1d)
