# tests/io: output targets checked before any work, staged folders that lose nothing, quoting.
add_executable(test_io test_files.cpp test_quote.cpp)
target_link_libraries(test_io PRIVATE granvisc::io granvisc_catch_main granvisc::warnings)
catch_discover_tests(test_io EXTRA_ARGS --warn NoTests TEST_PREFIX "io: ")
