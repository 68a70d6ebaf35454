# granvisc axisym tests: the solver's verification against exact solutions and its parts.
add_executable(test_axisym
  test_verification.cpp
  test_parts.cpp
  test_advection.cpp
  test_momentum_transport.cpp)
# OpenMP: test_parts.cpp runs the OpenMP loops of parallel.hpp itself.
target_link_libraries(test_axisym PRIVATE granvisc::axisym granvisc_catch_main granvisc::warnings OpenMP::OpenMP_CXX)
catch_discover_tests(test_axisym EXTRA_ARGS --warn NoTests TEST_PREFIX "axisym: " PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
