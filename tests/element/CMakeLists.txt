# tests/element: the element test's computation (projections of the input, the reported
# quantities), its report (JSON and text), its auto choice, tables of tensors and Fig. 3's geometry. The command is checked in tests/cli.
add_executable(test_element
  test_element.cpp
  test_element_report.cpp
  test_element_auto.cpp
  test_batch_table.cpp
  test_deviatoric_plane.cpp)
target_link_libraries(test_element PRIVATE granvisc::element granvisc_catch_main granvisc::warnings)
catch_discover_tests(test_element EXTRA_ARGS --warn NoTests TEST_PREFIX "element: ")
