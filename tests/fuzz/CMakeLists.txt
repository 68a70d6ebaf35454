# tests/fuzz: the command's contract under mutated input (fuzz_cli.cpp), in-process through
# granvisc::app::run plus a share of the cases as real processes; corpus/: every failure found,
# replayed first.
add_executable(fuzz_cli fuzz_cli.cpp)
target_link_libraries(fuzz_cli PRIVATE granvisc_cli granvisc_catch_main granvisc::warnings)
target_compile_definitions(fuzz_cli PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>"
                           GRANVISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fuzz_cli granvisc)
catch_discover_tests(fuzz_cli EXTRA_ARGS --warn NoTests TEST_PREFIX "fuzz: ")
