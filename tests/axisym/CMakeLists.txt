# granvisc axisym tests: verification against exact solutions, the solver's parts, coarse
# collapses, and the collapse subcommand's handling of bad flags.
add_executable(test_axisym
  test_verification.cpp
  test_parts.cpp
  test_collapse.cpp
  test_advection.cpp
  test_momentum_transport.cpp
  test_collapse_report.cpp
  test_collapse_tables.cpp
  test_collapse_figures.cpp
  test_collapse_auto.cpp)
# OpenMP: test_parts.cpp runs the OpenMP loops of parallel.hpp itself.
target_link_libraries(test_axisym PRIVATE granvisc::axisym granvisc_catch_main granvisc::warnings OpenMP::OpenMP_CXX)
catch_discover_tests(test_axisym EXTRA_ARGS --warn NoTests TEST_PREFIX "axisym: " PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
# The collapse subcommand as a user runs it: tests/cli (test_cli_collapse.cpp, collapse_signals.sh).
