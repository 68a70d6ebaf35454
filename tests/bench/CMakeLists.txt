# Benchmarks: separate targets, never part of ctest. Build with
#   cmake --build build --target benchmarks
add_custom_target(benchmarks)
add_executable(bench_rheology EXCLUDE_FROM_ALL bench_rheology.cpp)
target_link_libraries(bench_rheology PRIVATE granvisc::rheology)
add_dependencies(benchmarks bench_rheology)
