# granvisc foam tests: the case writer (granvisc_foam_tests, no OpenFOAM needed) and the case
# against the real OpenFOAM (granvisc_foam_openfoam_tests; needs tests/foam/install-openfoam.sh).
add_executable(granvisc_foam_write_case write_case.cpp)
target_link_libraries(granvisc_foam_write_case PRIVATE granvisc::foam granvisc::warnings)

# The writer, without OpenFOAM.
add_executable(test_foam test_writer.cpp test_case_report.cpp)
target_link_libraries(test_foam PRIVATE granvisc::foam granvisc_catch_main granvisc::warnings)
target_include_directories(test_foam PRIVATE ${PROJECT_SOURCE_DIR}/lib/foam/plugin)
target_compile_definitions(test_foam PRIVATE GRANVISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GRANVISC_FOAM_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/writer")
catch_discover_tests(test_foam EXTRA_ARGS --warn NoTests TEST_PREFIX "foam: ")

# Against the real OpenFOAM v1912. Never skipped: without OpenFOAM these tests fail with a
# message telling to run tests/foam/install-openfoam.sh. The wmake test builds the plug-in
# once (CTest fixture granvisc_foam_plugin); the run tests use that library.
set(foam_test_dir ${CMAKE_CURRENT_BINARY_DIR}/openfoam)
add_executable(test_foam_wmake test_wmake.cpp openfoam_helpers.cpp)
add_executable(test_foam_openfoam test_openfoam.cpp openfoam_helpers.cpp)
foreach(t test_foam_wmake test_foam_openfoam)
  target_link_libraries(${t} PRIVATE granvisc::foam granvisc_catch_main granvisc::warnings)
  target_compile_definitions(${t} PRIVATE GRANVISC_FOAM_TEST_DIR="${foam_test_dir}")
endforeach()
# the Courant-stepping run is compared with granvisc's own module
target_link_libraries(test_foam_openfoam PRIVATE granvisc::collapse)
catch_discover_tests(test_foam_wmake EXTRA_ARGS --warn NoTests TEST_PREFIX "foam: "
                     PROPERTIES FIXTURES_SETUP granvisc_foam_plugin TIMEOUT 600 LABELS openfoam)
# TIMEOUT: room for the longest engine run (the Newtonian limit) with the cores shared
catch_discover_tests(test_foam_openfoam EXTRA_ARGS --warn NoTests TEST_PREFIX "foam: "
                     PROPERTIES FIXTURES_REQUIRED granvisc_foam_plugin TIMEOUT 300 LABELS openfoam)

# The 3D domains and the diagnostics function object, serial and under mpirun -np 2.
add_executable(test_foam_openfoam_3d test_openfoam_3d.cpp openfoam_helpers.cpp)
target_link_libraries(test_foam_openfoam_3d PRIVATE granvisc::foam granvisc::collapse granvisc_catch_main granvisc::warnings)
target_compile_definitions(test_foam_openfoam_3d PRIVATE GRANVISC_FOAM_TEST_DIR="${foam_test_dir}")
catch_discover_tests(test_foam_openfoam_3d EXTRA_ARGS --warn NoTests TEST_PREFIX "foam: "
                     PROPERTIES FIXTURES_REQUIRED granvisc_foam_plugin TIMEOUT 600 LABELS openfoam)

# The command line: granvisc collapse --openfoam (exit codes, nothing written on bad input).
add_executable(test_foam_cli test_cli_openfoam.cpp)
target_link_libraries(test_foam_cli PRIVATE granvisc_catch_main nlohmann_json::nlohmann_json granvisc::warnings)
target_compile_definitions(test_foam_cli PRIVATE GRANVISC_EXE="$<TARGET_FILE:granvisc>"
                           GRANVISC_FOAM_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli")
add_dependencies(test_foam_cli granvisc)
catch_discover_tests(test_foam_cli EXTRA_ARGS --warn NoTests TEST_PREFIX "foam: ")
