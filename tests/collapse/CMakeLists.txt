# granvisc collapse tests (lib/collapse): the case's own keys, one run (coarse collapses, failure
# handling, threads), auto's pilot, the report, tables and figures, the aspect-ratio sweep on
# coarse grids and its text report, the low cylinder with mu(I); the restart state and a run
# resumed from it.
add_executable(test_collapse
  test_case_params.cpp
  test_run.cpp
  test_restart.cpp
  test_pilot.cpp
  test_report.cpp
  test_tables.cpp
  test_figures.cpp
  test_aspect_sweep.cpp
  test_aspect_sweep_report.cpp
  test_mu_i.cpp)
target_link_libraries(test_collapse PRIVATE granvisc::collapse granvisc::scene granvisc_catch_main granvisc::warnings)
catch_discover_tests(test_collapse EXTRA_ARGS --warn NoTests TEST_PREFIX "collapse: "
                     PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
# The collapse subcommand as a user runs it: tests/cli (test_cli_collapse.cpp, collapse_signals.sh).
