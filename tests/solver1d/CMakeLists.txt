# tests/solver1d: the IDA inclined-layer solver (1D against Bagnold, quasi-2D epsilon scaling)
# and the `granvisc shallow` command (run as a built binary).
add_executable(test_solver1d
  test_layer1d.cpp
  test_march.cpp
)
target_link_libraries(test_solver1d PRIVATE granvisc_catch_main granvisc::solver1d granvisc::warnings)
catch_discover_tests(test_solver1d TEST_PREFIX "solver1d: ")
