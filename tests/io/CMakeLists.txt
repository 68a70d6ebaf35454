# tests/io: output targets checked before any work, staged folders that lose nothing, quoting,
# .npy files, tables of numbers, outputs that appear only when complete, records with units.
add_executable(test_io test_files.cpp test_quote.cpp test_npy.cpp test_table.cpp test_stream_file.cpp test_record.cpp)
target_link_libraries(test_io PRIVATE granvisc::io granvisc_catch_main granvisc::warnings)
catch_discover_tests(test_io EXTRA_ARGS --warn NoTests TEST_PREFIX "io: ")
