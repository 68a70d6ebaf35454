# tests/solver1d: the IDA inclined-layer solver (1D against Bagnold, quasi-2D epsilon scaling),
# auto's choice and the report, and the `granvisc shallow` command (run as a built binary).
add_executable(test_solver1d
  test_layer1d.cpp
  test_march.cpp
  test_transient.cpp
  test_shallow_auto.cpp
  test_shallow_report.cpp
)
target_link_libraries(test_solver1d PRIVATE granvisc_catch_main granvisc::solver1d granvisc::warnings)
catch_discover_tests(test_solver1d EXTRA_ARGS --warn NoTests TEST_PREFIX "solver1d: ")

# The command as a user runs it.
add_executable(test_shallow_cli test_shallow_cli.cpp)
target_link_libraries(test_shallow_cli PRIVATE granvisc_catch_main nlohmann_json::nlohmann_json granvisc::warnings
                      granvisc::solver1d)
target_compile_definitions(test_shallow_cli PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>")
add_dependencies(test_shallow_cli granvisc)
catch_discover_tests(test_shallow_cli EXTRA_ARGS --warn NoTests TEST_PREFIX "solver1d: ")
