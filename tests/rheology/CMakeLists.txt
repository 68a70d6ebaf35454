add_executable(test_rheology
  test_invariants.cpp
  test_lode.cpp
  test_viscosity.cpp
  test_friction.cpp
  test_barodesy.cpp
  test_element.cpp
  test_batch.cpp
  test_registry.cpp)
target_link_libraries(test_rheology PRIVATE granvisc::rheology granvisc::element granvisc_catch_main)
catch_discover_tests(test_rheology EXTRA_ARGS --warn NoTests TEST_PREFIX "rheology: ")
