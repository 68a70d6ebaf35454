# granvisc::rheology - the header-only rheology kernel (plain C++14, no dependencies), included
# as it is by the CLI, both solvers and the OpenFOAM plug-in.
add_library(granvisc_rheology INTERFACE)
target_include_directories(granvisc_rheology INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(granvisc::rheology ALIAS granvisc_rheology)
# sqrt without errno and no floating-point traps, so that the batch loop (batch.hpp) vectorises
# (granvisc never reads errno nor enables FP exceptions; the results do not change).
target_compile_options(granvisc_rheology INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fno-trapping-math>)

# The OpenFOAM plug-in is compiled by wmake in C++14 mode: keep the kernel C++14 clean.
add_library(granvisc_rheology_cxx14_check OBJECT cxx14_check.cpp)
target_link_libraries(granvisc_rheology_cxx14_check PRIVATE granvisc_rheology granvisc::warnings)
set_target_properties(granvisc_rheology_cxx14_check PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(granvisc_rheology_cxx14_check PRIVATE -Werror)
