# granvisc axisym tests: verification against exact solutions, the solver's parts, coarse
# collapses, and the collapse subcommand's handling of bad flags.
add_executable(test_axisym
  test_verification.cpp
  test_parts.cpp
  test_collapse.cpp
  test_advection.cpp
  test_momentum_transport.cpp
  test_aspect_sweep.cpp)
# OpenMP: test_parts.cpp runs the OpenMP loops of parallel.hpp itself.
target_link_libraries(test_axisym PRIVATE granvisc::axisym granvisc::collapse_sweep granvisc_catch_main granvisc::warnings OpenMP::OpenMP_CXX)
catch_discover_tests(test_axisym EXTRA_ARGS --warn NoTests TEST_PREFIX "axisym: " PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

# Bad flags: one line on stderr naming the value, nothing on stdout, exit code 2, before any
# computation. Each entry: the flags | what the message must contain.
foreach(entry
    "--run --cell 0.0031|numerics.cell = 0.0031"
    "--run --case cylinder-medium|geometry.case: \"cylinder-medium\" is not one of"
    "--run --models dp,xx|effects.yield_surface[1]: \"xx\""
    "--run --phi 95|material.phi_deg: 95 deg is out of range"
    "--run --nu-max 1e-6|nu_max = 1e-06"
    "--run --diagnostics profiles,nonsense|effects.diagnostics[1]: \"nonsense\""
    "--run --h0 0.25|geometry.h0 = 0.25: expected < geometry.domain_z = 0.2 m"
    "--run --t-end -1|numerics.t_end: -1 s is out of range"
    "--run --linear-solver gmres|numerics.linear_solver: \"gmres\""
    "--run --advection central|numerics.advection: \"central\""
    "--run --momentum-transport lagrangian|numerics.momentum_transport: \"lagrangian\""
    "--run --wall-viscosity slip|numerics.wall_viscosity: \"slip\""
    "--run --max-courant 0|numerics.max_courant: 0 is out of range"
    "--run --contour-levels 0.1,1.5|output.contour_levels[1]: 1.5 is out of range"
    "--sweep-aspect 0|geometry.sweep_aspect[0]: 0 is out of range: expected > 0"
    "--sweep-aspect 0.5,-1|geometry.sweep_aspect[1]: -1 is out of range"
    "--sweep-aspect=|--sweep-aspect"
    "--sweep-aspect abc|is not a number"
    "--sweep-aspect 2,1|expected > the one before it, 2 (an increasing list)"
    "--sweep-aspect 1 --cell 0.01|--cell 0.01: not used by --sweep-aspect"
    "--sweep-aspect 1 --case ring|laws are for cylinders (expected --shape cylinder)"
    "--sweep-aspect 1 --models auto|--models auto: the sweep runs every model"
    "--sweep-aspect 1 --sweep-hold mass|geometry.sweep_held_fixed: \"mass\"")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 bad)
  list(GET parts 1 expect)
  string(REPLACE " " ";" args "${bad}")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  add_test(NAME "axisym: collapse bad flag ${bad}"
           COMMAND sh -c "\"$<TARGET_FILE:granvisc>\" collapse \"$@\" >out_${id}.txt 2>err_${id}.txt; rc=$?; test $rc -eq 2 && test ! -s out_${id}.txt && test $(wc -l < err_${id}.txt) -eq 1 && grep -qF -- '${expect}' err_${id}.txt" sh ${args}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# An existing output folder is refused (exit 2, one line naming --force, nothing on stdout, the
# folder untouched) without --force.
add_test(NAME "axisym: collapse refuses an existing --out folder"
         COMMAND sh -c "rm -rf existing && mkdir -p existing && touch existing/x && \"$<TARGET_FILE:granvisc>\" collapse --run --cell 0.02 --case cylinder-tall --out existing >out_existing.txt 2>err_existing.txt; rc=$?; test $rc -eq 2 && test ! -s out_existing.txt && test $(wc -l < err_existing.txt) -eq 1 && grep -q -- --force err_existing.txt && test -f existing/x && test $(ls existing | wc -l) -eq 1"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# Ctrl-C (SIGINT) and a scheduler's SIGTERM end a long run after the current step: exit code 128 +
# the signal, one line on stderr naming it, the state written (the interrupted VTK, the profiles,
# a summary whose run says "interrupted") into the --out folder, and no staging folder left.
# The run is sent the signal 1 s after it has staged its output folder (its handlers are in place
# by then), long before its t_end of 100 s.
add_test(NAME "axisym: collapse stops cleanly on SIGINT and SIGTERM"
         COMMAND sh -c "for sig in INT TERM; do rm -rf stop_$sig .stop_$sig.tmp*; \"$<TARGET_FILE:granvisc>\" collapse --run --cell 0.01 --t-end 100 --models dp --threads 1 --diagnostics profiles --out stop_$sig >stop_$sig.out 2>stop_$sig.err & pid=$!; n=0; while [ -z \"$(ls -a | grep -F .stop_$sig.tmp)\" ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n+1)); done; sleep 1; kill -$sig $pid; wait $pid; rc=$?; if [ $sig = INT ]; then want=130; else want=143; fi; test $rc -eq $want || { echo \"SIG$sig: exit $rc, expected $want\"; exit 1; }; test $(wc -l < stop_$sig.err) -eq 1 && grep -q \"interrupted (SIG$sig)\" stop_$sig.err && test -s stop_$sig/vtk/dp.pvd && test -s stop_$sig/vtk/dp_*_interrupted.vti && test -s stop_$sig/profiles.csv && python3 -c 'import json, sys; r = json.load(open(sys.argv[1]))[\"runs\"][0]; assert r[\"status\"] == \"interrupted\", r[\"status\"]' stop_$sig/summary.json && test -z \"$(ls -a | grep -F .stop_$sig.tmp)\" || exit 1; done"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# With no contour levels the deposits are still compared (runout, volume, height).
add_test(NAME "axisym: collapse --contour-levels empty still compares the deposits"
         COMMAND sh -c "\"$<TARGET_FILE:granvisc>\" collapse --run --cell 0.02 --t-end 0.02 --models dp,mn --threads 1 --diagnostics none --contour-levels '' --json > empty_levels.json && python3 -c 'import json; r = json.load(open(\"empty_levels.json\"))[\"runs\"]; d = r[1][\"deposit_difference\"]; assert d[\"contours\"] == [] and r[0][\"contours\"] == [] and d[\"volume\"] >= 0 and \"runout\" in d'"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The text summary of a ring (no Lube et al. runout) prints no NaN: "-" in its place.
add_test(NAME "axisym: collapse text summary of a ring has no nan"
         COMMAND sh -c "\"$<TARGET_FILE:granvisc>\" collapse --run --case ring --cell 0.02 --t-end 0.02 --models dp,mn --threads 1 --diagnostics none > ring.txt && grep -q 'mn against dp' ring.txt && ! grep -qi nan ring.txt"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# --json prints exactly one JSON document with the fixed keys, and nothing else on stdout; the
# second model's deposit is compared with the first's (its runout change = the runouts' ratio - 1).
add_test(NAME "axisym: collapse --json summary"
         COMMAND sh -c "\"$<TARGET_FILE:granvisc>\" collapse --run --case cylinder-tall --cell 0.02 --t-end 0.2 --models dp,mn --threads 1 --json > summary.json && python3 -c 'import json; d = json.load(open(\"summary.json\")); r = d[\"runs\"]; assert d[\"case\"] == \"cylinder-tall\" and len(r) == 2 and all(k in r[0] for k in (\"model\", \"runout\", \"final_height\", \"volume_error\", \"steps\", \"dt_mean\", \"wall_s\", \"dissipation_fraction_lode_5deg\")) and \"scene\" in d and \"deposit_difference\" not in r[0] and r[1][\"deposit_difference\"][\"reference\"] == \"dp\" and abs(r[1][\"deposit_difference\"][\"runout\"] - (r[1][\"runout\"] / r[0][\"runout\"] - 1)) < 1e-12 and len(r[1][\"deposit_difference\"][\"contours\"]) == 3 and 0 <= r[1][\"deposit_difference\"][\"volume\"] < 1 and len(r[0][\"contours\"]) == 3 and all(abs(c[\"h\"] - f * 0.2) < 1e-15 for c, f in zip(r[0][\"contours\"], (0.05, 0.1, 0.2))) and r[0][\"runout\"] >= r[0][\"contours\"][0][\"r\"] >= r[0][\"contours\"][1][\"r\"] >= r[0][\"contours\"][2][\"r\"] > 0'"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# examples/collapse_accuracy.py (the tables of examples/README.md) still runs against this
# binary: six tables (6 '#### ' headers, 23 lines starting '| '), no NaN.
add_test(NAME "axisym: examples/collapse_accuracy.py --quick"
         COMMAND sh -c "python3 \"${CMAKE_SOURCE_DIR}/examples/collapse_accuracy.py\" --quick --threads 1 --exe \"$<TARGET_FILE:granvisc>\" > accuracy.md && test $(grep -c '^#### ' accuracy.md) -eq 6 && test $(grep -c '^| ' accuracy.md) -eq 23 && ! grep -qi nan accuracy.md"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# --sweep-aspect with --out: sweep.json (the --json document), sweep.svg (two panels) and sweep.txt
# in a folder staged and renamed; an existing folder is refused without --force.
add_test(NAME "axisym: collapse --sweep-aspect writes its folder"
         COMMAND sh -c "rm -rf sweep_out && \"$<TARGET_FILE:granvisc>\" collapse --sweep-aspect 0.5,2 --sweep-cells 4 --models dp,mn --sweep-workers 2 --out sweep_out > sweep.txt && test -s sweep_out/sweep.svg && test $(grep -c '<svg' sweep_out/sweep.svg) -eq 3 && grep -q 'Lube: runout' sweep_out/sweep.svg && grep -q 'MC and MN against DP' sweep_out/sweep.svg && grep -q '^output: ' sweep.txt && grep -q '^2 ' sweep_out/sweep.txt && python3 -c 'import json; d = json.load(open(\"sweep_out/sweep.json\")); assert d[\"document\"] == \"collapse-sweep\" and [p[\"a\"] for p in d[\"points\"]] == [0.5, 2] and d[\"models\"] == [\"dp\", \"mn\"]' && \"$<TARGET_FILE:granvisc>\" collapse --sweep-aspect 0.5 --sweep-cells 4 --out sweep_out 2> sweep_err.txt; test $? -eq 2 && grep -q -- --force sweep_err.txt"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# examples/collapse_sweep_accuracy.py (the sweep's tables in lib/axisym/README.md) still runs against
# this binary: two tables (7 lines starting "| ": two headers, four (a, model) rows, one resolution row), no NaN.
add_test(NAME "axisym: examples/collapse_sweep_accuracy.py --quick"
         COMMAND sh -c "python3 \"${CMAKE_SOURCE_DIR}/examples/collapse_sweep_accuracy.py\" --quick --exe \"$<TARGET_FILE:granvisc>\" > sweep_accuracy.md && test $(grep -c '^#### ' sweep_accuracy.md) -eq 2 && test $(grep -c '^| ' sweep_accuracy.md) -eq 7 && ! grep -qi nan sweep_accuracy.md"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
