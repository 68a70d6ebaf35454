# granvisc axisym tests: verification against exact solutions, the solver's parts, coarse
# collapses, and the collapse subcommand's handling of bad flags.
add_executable(test_axisym
  test_verification.cpp
  test_parts.cpp
  test_collapse.cpp)
target_link_libraries(test_axisym PRIVATE granvisc::axisym granvisc_catch_main)
catch_discover_tests(test_axisym TEST_PREFIX "axisym: " PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

# Bad flags: one line on stderr naming the value, nothing on stdout, exit code 2, before any
# computation. Each entry: the flags | what the message must contain.
foreach(entry
    "--run --cell 0.0031|numerics.cell"
    "--run --case cylinder-medium|geometry.case: \"cylinder-medium\" is not one of"
    "--run --models dp,xx|effects.yield_surface[1]: \"xx\""
    "--run --phi 95|material.phi_deg: 95 deg is out of range"
    "--run --nu-max 1e-6|nu_max"
    "--run --diagnostics profiles,nonsense|effects.diagnostics[1]: \"nonsense\""
    "--run --h0 0.25|h0"
    "--run --t-end -1|numerics.t_end: -1 s is out of range"
    "--run --linear-solver gmres|numerics.linear_solver: \"gmres\""
    "--run --max-courant 0|numerics.max_courant: 0 is out of range")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 bad)
  list(GET parts 1 expect)
  string(REPLACE " " ";" args "${bad}")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  add_test(NAME "axisym: collapse bad flag ${bad}"
           COMMAND sh -c "\"$<TARGET_FILE:granvisc>\" collapse \"$@\" >out_${id}.txt 2>err_${id}.txt; rc=$?; test $rc -eq 2 && test ! -s out_${id}.txt && test $(wc -l < err_${id}.txt) -eq 1 && grep -qF -- '${expect}' err_${id}.txt" sh ${args}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# An existing output folder is refused (exit 2) without --force.
add_test(NAME "axisym: collapse refuses an existing --out folder"
         COMMAND sh -c "mkdir -p existing && touch existing/x && \"$<TARGET_FILE:granvisc>\" collapse --run --cell 0.02 --case cylinder-tall --out existing >/dev/null 2>&1; test $? -eq 2"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# --json prints one JSON document with the fixed keys.
add_test(NAME "axisym: collapse --json summary"
         COMMAND sh -c "\"$<TARGET_FILE:granvisc>\" collapse --run --case cylinder-tall --cell 0.02 --t-end 0.2 --models dp,mn --threads 1 --json > summary.json && grep -q '\"runs\"' summary.json && grep -q '\"dissipation_fraction_lode_5deg\"' summary.json && grep -q '\"dt_mean\"' summary.json && grep -q '\"case\": \"cylinder-tall\"' summary.json"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
