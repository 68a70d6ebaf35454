# tests/shallow: the inclined-layer study (lib/shallow): auto's choice per epsilon and the report,
# and the `granvisc shallow` command (run as a built binary).
add_executable(test_shallow test_auto_choice.cpp test_report.cpp test_sweep.cpp test_profiles.cpp)
target_link_libraries(test_shallow PRIVATE granvisc_catch_main granvisc::shallow granvisc::warnings)
catch_discover_tests(test_shallow EXTRA_ARGS --warn NoTests TEST_PREFIX "shallow: ")

# The command as a user runs it.
add_executable(test_shallow_cli test_shallow_cli.cpp)
target_link_libraries(test_shallow_cli PRIVATE granvisc_catch_main nlohmann_json::nlohmann_json granvisc::warnings
                      granvisc::shallow granvisc::scene)
target_compile_definitions(test_shallow_cli PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>")
add_dependencies(test_shallow_cli granvisc)
catch_discover_tests(test_shallow_cli EXTRA_ARGS --warn NoTests TEST_PREFIX "shallow: ")

# Ctrl-C and SIGTERM during a sweep or a 1D run: stopped within a step, exit 128 + the signal.
add_test(NAME "shallow: the sweep and the 1D run stop cleanly on SIGINT and SIGTERM"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shallow_signals.sh $<TARGET_FILE:granvisc> ${CMAKE_CURRENT_BINARY_DIR}/signals)
