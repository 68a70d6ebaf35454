cmake_minimum_required(VERSION 3.25)
project(granvisc VERSION 0.2.0
        DESCRIPTION "Granular viscosities from plastic yield surfaces (Rauter, Barker & Fellin 2020)"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(GRANVISC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(GRANVISC_BUILD_BENCHMARKS "Build the benchmark targets (not part of 'all')" ON)
option(GRANVISC_KERNEL_ONLY
       "Build and install only the header-only rheology kernel (no SUNDIALS, CLI11, OpenMP, ...)" OFF)

# AddressSanitizer and UndefinedBehaviorSanitizer (float-to-integer overflow included) for every
# target; any finding aborts the test that made it. .ci/run builds it in build-asan.
option(GRANVISC_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow (findings abort)" OFF)
if(GRANVISC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fsanitize=float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for granvisc's own targets (not for third-party headers, found as SYSTEM).
add_library(granvisc_warnings INTERFACE)
target_compile_options(granvisc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
add_library(granvisc::warnings ALIAS granvisc_warnings)

if(GRANVISC_KERNEL_ONLY)
  # The kernel, its C++14 check, its tests (Catch2 only) and its benchmark.
  add_subdirectory(lib/rheology)
else()
  # Dependencies: Debian 12 packages libeigen3-dev libcli11-dev nlohmann-json3-dev
  # libsundials-dev catch2.
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(CLI11 2 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(SUNDIALS 6 REQUIRED)
  find_package(Threads REQUIRED)
  find_package(OpenMP REQUIRED COMPONENTS CXX)

  add_subdirectory(lib)
  add_subdirectory(solver1d)
  add_subdirectory(lib/capi)  # after the libraries it links
  add_subdirectory(app)
endif()

if(GRANVISC_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

if(GRANVISC_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# The CMake package: find_package(granvisc) in another project gives granvisc::rheology (the
# header-only kernel; it needs no other package, so the config finds no dependencies).
include(CMakePackageConfigHelpers)
set(GRANVISC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/granvisc)
install(EXPORT granvisc-targets NAMESPACE granvisc:: FILE granvisc-targets.cmake
        DESTINATION ${GRANVISC_CMAKE_DIR})
configure_package_config_file(lib/granvisc-config.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/granvisc-config.cmake
                              INSTALL_DESTINATION ${GRANVISC_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/granvisc-config-version.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/granvisc-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/granvisc-config-version.cmake
        DESTINATION ${GRANVISC_CMAKE_DIR})
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The modules' READMEs, in the source tree's layout (so the README's links to them hold).
file(GLOB granvisc_module_readmes RELATIVE ${PROJECT_SOURCE_DIR} lib/README.md lib/*/README.md solver1d/README.md)
foreach(readme ${granvisc_module_readmes})
  get_filename_component(module_dir ${readme} DIRECTORY)
  install(FILES ${readme} DESTINATION ${CMAKE_INSTALL_DOCDIR}/${module_dir})
endforeach()
