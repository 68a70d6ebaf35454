# granvisc foam tests: the case writer (granvisc_foam_tests, no OpenFOAM needed) and the case
# against the real OpenFOAM (granvisc_foam_openfoam_tests; needs tests/foam/install-openfoam.sh).
add_executable(granvisc_foam_write_case write_case.cpp)
target_link_libraries(granvisc_foam_write_case PRIVATE granvisc::foam granvisc::warnings)
