add_executable(test_cli test_cli_main.cpp test_cli_element.cpp test_cli_scene.cpp test_cli_reliability.cpp
               test_cli_registry.cpp test_cli_batch.cpp test_cli_vtk.cpp test_cli_schema.cpp test_cli_help.cpp
               test_cli_figures.cpp test_cli_collapse.cpp test_cli_refusals.cpp)
target_link_libraries(test_cli PRIVATE granvisc_catch_main nlohmann_json::nlohmann_json granvisc::warnings granvisc::io
                      granvisc::rheology granvisc::collapse granvisc::c)
target_compile_definitions(test_cli PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>" GRANVISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli granvisc)
catch_discover_tests(test_cli EXTRA_ARGS --warn NoTests TEST_PREFIX "cli: ")

# What only a process shows (stdout on a full disk, a FIFO, signals, limits, staging folders).
add_test(NAME "cli: the process keeps its exit codes and leaves nothing half-written (/dev/full, FIFO, SIGHUP, auto pilot, limits, staging)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reliability.sh $<TARGET_FILE:granvisc> ${CMAKE_CURRENT_BINARY_DIR}/reliability)
# Ctrl-C and SIGTERM during a collapse: the state written, exit 128 + the signal.
add_test(NAME "cli: collapse stops cleanly on SIGINT and SIGTERM"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collapse_signals.sh $<TARGET_FILE:granvisc> ${CMAKE_CURRENT_BINARY_DIR}/signals)
# A collapse stopped (--max-steps, SIGINT) or killed (SIGKILL, at several points) and resumed: the
# uninterrupted run's output, bitwise; --resume's refusals.
add_test(NAME "cli: collapse resumed after --max-steps, SIGINT and SIGKILL ends bitwise as the run never stopped"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collapse_resume.sh $<TARGET_FILE:granvisc> ${CMAKE_CURRENT_BINARY_DIR}/resume)
# An aspect sweep stopped (--max-steps) or killed and resumed: its finished runs kept, its report
# as the uninterrupted sweep's.
add_test(NAME "cli: a resumed aspect sweep skips its finished collapses and ends as the sweep never stopped"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collapse_resume_sweep.sh $<TARGET_FILE:granvisc> ${CMAKE_CURRENT_BINARY_DIR}/resume_sweep)
