add_executable(test_axisym
  test_verification.cpp)
target_link_libraries(test_axisym PRIVATE granvisc::axisym granvisc_catch_main)
catch_discover_tests(test_axisym TEST_PREFIX "axisym: ")
