# tests/solver1d: the IDA inclined-layer solver (1D against Bagnold, quasi-2D epsilon scaling;
# the scaling over several epsilons runs through granvisc::shallow's sweep).
add_executable(test_solver1d
  test_layer1d.cpp
  test_march.cpp
  test_transient.cpp
  test_profiles.cpp
)
target_link_libraries(test_solver1d PRIVATE granvisc_catch_main granvisc::solver1d granvisc::shallow granvisc::warnings)
catch_discover_tests(test_solver1d EXTRA_ARGS --warn NoTests TEST_PREFIX "solver1d: ")
