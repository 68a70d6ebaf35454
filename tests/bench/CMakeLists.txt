# Benchmarks: separate targets, never part of ctest. Build with
#   cmake --build build --target benchmarks
add_custom_target(benchmarks)
add_executable(bench_rheology EXCLUDE_FROM_ALL bench_rheology.cpp)
target_link_libraries(bench_rheology PRIVATE granvisc::rheology granvisc::warnings)
add_dependencies(benchmarks bench_rheology)
if(NOT GRANVISC_KERNEL_ONLY)
  add_executable(bench_collapse EXCLUDE_FROM_ALL bench_collapse.cpp)
  target_link_libraries(bench_collapse PRIVATE granvisc::axisym granvisc::warnings OpenMP::OpenMP_CXX)
  add_dependencies(benchmarks bench_collapse)
  add_executable(bench_batch EXCLUDE_FROM_ALL bench_batch.cpp)
  target_link_libraries(bench_batch PRIVATE granvisc::io granvisc::warnings)
  target_compile_definitions(bench_batch PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>"
                             GRANVISC_PYTHON_DIR="${PROJECT_BINARY_DIR}/lib/capi/python")
  add_dependencies(bench_batch granvisc granvisc_c)
  add_dependencies(benchmarks bench_batch)
endif()
