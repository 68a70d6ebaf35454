# granvisc tests: Catch2 v2, one executable per library folder, each test case registered with
# CTest. A shared main keeps each test executable's compile small. Every catch_discover_tests
# passes --warn NoTests: a CTest entry whose filter matches no test case fails instead of passing
# with "No tests ran" (CTest splits a test name at ';', so a name with one matches nothing).
include(Catch)
add_library(granvisc_catch_main STATIC catch_main.cpp)
target_link_libraries(granvisc_catch_main PUBLIC Catch2::Catch2 PRIVATE granvisc::warnings)

add_subdirectory(rheology)
if(NOT GRANVISC_KERNEL_ONLY)
  add_subdirectory(cli)
  add_subdirectory(element)
  add_subdirectory(io)
  add_subdirectory(plot)
  add_subdirectory(scene)
  add_subdirectory(fuzz)
  add_subdirectory(collapse)
  add_subdirectory(axisym)
  add_subdirectory(solver1d)
  add_subdirectory(shallow)
  add_subdirectory(foam)
  add_subdirectory(install)
  add_subdirectory(python)
endif()
