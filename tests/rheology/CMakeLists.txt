# The kernel's tests need only Catch2 (and build with GRANVISC_KERNEL_ONLY); the registry test
# also needs granvisc::element.
add_executable(test_rheology
  test_invariants.cpp
  test_lode.cpp
  test_viscosity.cpp
  test_friction.cpp
  test_barodesy.cpp
  test_batch.cpp
  test_batch_laws.cpp
  test_batch_fpe.cpp
  test_material.cpp)
target_link_libraries(test_rheology PRIVATE granvisc::rheology granvisc_catch_main granvisc::warnings)
if(NOT GRANVISC_KERNEL_ONLY)
  target_sources(test_rheology PRIVATE test_registry.cpp)
  target_link_libraries(test_rheology PRIVATE granvisc::element)
endif()
catch_discover_tests(test_rheology EXTRA_ARGS --warn NoTests TEST_PREFIX "rheology: ")
