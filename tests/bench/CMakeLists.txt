# Benchmarks: separate targets, never part of ctest. Build with
#   cmake --build build --target benchmarks
add_custom_target(benchmarks)
add_executable(bench_rheology EXCLUDE_FROM_ALL bench_rheology.cpp)
target_link_libraries(bench_rheology PRIVATE granvisc::rheology granvisc::warnings)
add_dependencies(benchmarks bench_rheology)
if(NOT GRANVISC_KERNEL_ONLY)
  add_executable(bench_collapse EXCLUDE_FROM_ALL bench_collapse.cpp)
  target_link_libraries(bench_collapse PRIVATE granvisc::collapse granvisc::warnings OpenMP::OpenMP_CXX)
  add_dependencies(benchmarks bench_collapse)
  # the sliding sheet (Coulomb's block) for examples/accuracy_cost.py
  add_executable(bench_sliding_sheet EXCLUDE_FROM_ALL bench_sliding_sheet.cpp)
  target_link_libraries(bench_sliding_sheet PRIVATE granvisc::collapse granvisc::warnings)
  add_dependencies(benchmarks bench_sliding_sheet)
  # Huppert's viscous current's spreading rate over the cell size (lib/axisym/README.md)
  add_executable(bench_huppert EXCLUDE_FROM_ALL bench_huppert.cpp)
  target_link_libraries(bench_huppert PRIVATE granvisc::axisym granvisc::warnings)
  add_dependencies(benchmarks bench_huppert)
  # how the collapse's cost grows from 5 to 0.83 mm: a table on stdout,
  # the log-log picture in the build tree (tests/bench/README.md)
  add_custom_target(bench_growth
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_growth.py --bench $<TARGET_FILE:bench_collapse>
            --svg ${CMAKE_CURRENT_BINARY_DIR}/bench_growth.svg
    DEPENDS bench_collapse USES_TERMINAL)
  add_executable(bench_batch EXCLUDE_FROM_ALL bench_batch.cpp)
  target_link_libraries(bench_batch PRIVATE granvisc::io granvisc::warnings)
  target_compile_definitions(bench_batch PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>"
                             GRANVISC_PYTHON_DIR="${PROJECT_BINARY_DIR}/lib/capi/python")
  add_dependencies(bench_batch granvisc granvisc_c)
  add_dependencies(benchmarks bench_batch)
endif()
