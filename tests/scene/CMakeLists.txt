# tests/scene: the one parser of numeric flags, scene files read with their limits, the
# schema made from the declared parameters, and the record of an auto choice.
add_executable(test_scene test_number_text.cpp test_scene_file.cpp test_schema.cpp test_choice_record.cpp)
target_link_libraries(test_scene PRIVATE granvisc::scene granvisc_catch_main granvisc::warnings)
catch_discover_tests(test_scene EXTRA_ARGS --warn NoTests TEST_PREFIX "scene: ")
