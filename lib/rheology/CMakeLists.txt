# granvisc::rheology - the header-only rheology kernel (plain C++14, no dependencies), included
# as it is by the CLI, both solvers and the OpenFOAM plug-in, and installed with a CMake package
# (find_package(granvisc) + target_link_libraries(app PRIVATE granvisc::rheology)).
add_library(granvisc_rheology INTERFACE)
target_include_directories(granvisc_rheology INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(granvisc_rheology INTERFACE cxx_std_14)
set_target_properties(granvisc_rheology PROPERTIES EXPORT_NAME rheology)
add_library(granvisc::rheology ALIAS granvisc_rheology)
# Floating-point flags for the vectorised loop of ViscosityBatch (batch.hpp). GCC keeps sqrt and
# the divisions conditional (a call that may set errno, an operation that may trap), so the
# branch-free loop does not vectorise without -fno-math-errno -fno-trapping-math. The kernel is
# header-only, so that loop is compiled in the consumer's translation unit: the flags are an
# INTERFACE requirement of this target (and so of the installed granvisc::rheology), not a
# global flag. They change no result (no value depends on errno or on a trap); a consumer that
# enables floating-point traps (OpenFOAM's FOAM_SIGFPE) is safe, because the batch loop only
# divides by values it has made nonzero (tests/foam runs the plug-in with trapping on). The
# OpenFOAM plug-in, built by wmake, sets the same two flags in lib/foam/plugin/Make/options.
target_compile_options(granvisc_rheology INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fno-trapping-math>)
install(DIRECTORY include/granvisc/rheology DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granvisc
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS granvisc_rheology EXPORT granvisc-targets)

# The OpenFOAM plug-in is compiled by wmake in C++14 mode: keep the kernel C++14 clean.
add_library(granvisc_rheology_cxx14_check OBJECT cxx14_check.cpp)
target_link_libraries(granvisc_rheology_cxx14_check PRIVATE granvisc_rheology granvisc::warnings)
set_target_properties(granvisc_rheology_cxx14_check PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(granvisc_rheology_cxx14_check PRIVATE -Werror)
