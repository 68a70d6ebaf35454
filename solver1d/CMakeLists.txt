# solver1d: the inclined-layer DAE on SUNDIALS IDA (issue 3).
# granvisc::solver1d - the solver: 1D (Bagnold-verified) and quasi-2D (transient on N_x stations,
# or downslope-marching) modes and the per-station statistics of the Lode angle. The study above
# it (the epsilon sweep, auto, the report) is granvisc::shallow (lib/shallow).
add_library(granvisc_solver1d STATIC
  src/ida.cpp
  src/layer.cpp
  src/layer1d.cpp
  src/march.cpp
  src/quasi2d_stats.cpp
  src/transient_residual.cpp
  src/transient_preconditioner.cpp
  src/transient.cpp
  src/quasi2d.cpp
)
target_include_directories(granvisc_solver1d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granvisc_solver1d
  PUBLIC granvisc::rheology SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
         SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
         SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
         SUNDIALS::sunlinsolspgmr_shared
  PRIVATE granvisc::io granvisc::warnings Threads::Threads Eigen3::Eigen)
add_library(granvisc::solver1d ALIAS granvisc_solver1d)
