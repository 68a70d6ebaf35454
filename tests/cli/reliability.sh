#!/usr/bin/env bash
# The promises a process makes that an in-process test cannot see: a failed write to stdout,
# a FIFO given as a scene, signals (SIGHUP like SIGTERM, the auto pilot run interruptible), the
# step limit, a trailing slash, and the staging folders of killed runs.
# Usage: reliability.sh GRANVISC WORKDIR
set -u
G=$1
W=$2
rm -rf "$W" && mkdir -p "$W" && cd "$W" || exit 1
fail() { echo "FAIL: $*"; for f in out.txt err.txt; do [ -f $f ] && { echo "--- $f"; head -c 2000 $f; }; done; exit 1; }
no_staging() { [ -z "$(ls -a | grep -F .tmp-)" ] || fail "staging folder left: $(ls -a | grep -F .tmp-)"; }
RUN="collapse --run --cell 0.02 --models dp --threads 1 --diagnostics none"

# a full disk on stdout: exit 1 and a message, for every kind of output
for args in "element --table1" "element --table1 --json" "shallow --scene-keys" "collapse --json" "element --help"; do
    $G $args > /dev/full 2> err.txt
    rc=$?
    [ $rc -eq 1 ] || fail "$args > /dev/full: exit $rc, expected 1"
    grep -q "^granvisc: error: cannot write to standard output (No space left on device)$" err.txt || fail "$args > /dev/full: message"
done

# a FIFO as a scene is refused at once, not read (reading would block)
mkfifo fifo.json
timeout 20 $G element --table1 --scene fifo.json > out.txt 2> err.txt
rc=$?
[ $rc -eq 2 ] || fail "--scene FIFO: exit $rc, expected 2"
grep -q "is not a regular file" err.txt || fail "--scene FIFO: message"
[ ! -s out.txt ] || fail "--scene FIFO: stdout"

# --out DIR/ (trailing slash): the run lands in DIR
$G $RUN --t-end 0.01 --out res/ > out.txt 2> err.txt || fail "--out res/: exit $?"
[ -f res/summary.json ] || fail "--out res/: no res/summary.json"
no_staging

# the step limit: exit 1 naming the time reached, the last good state kept
$G $RUN --t-end 1 --max-steps 3 --out lim > out.txt 2> err.txt
rc=$?
[ $rc -eq 1 ] || fail "--max-steps 3: exit $rc, expected 1"
grep -q "dp: step limit (3 steps) reached at t = [0-9.e-]* s of t_end = 1 s; the last good state is in 'lim/vtk'" err.txt ||
    fail "--max-steps 3: message"
f=$(ls lim/vtk/dp_*_last_good.vti 2> /dev/null | head -n 1); [ -s "$f" ] || fail "--max-steps 3: no last good state"
$G $RUN --t-end 100 --max-wall 0.5 > out.txt 2> err.txt
rc=$?
[ $rc -eq 1 ] || fail "--max-wall 0.5: exit $rc, expected 1"
grep -q "wall-time limit (0.5 s) reached at t = " err.txt || fail "--max-wall: message"

# a staging folder of a killed run (pid 4194305 is above Linux's pid_max: gone) is named,
# kept, and removed with --clean-staging
mkdir -p .st.tmp-4194305-0/vtk
$G $RUN --t-end 0.01 --out st > out.txt 2> err.txt || fail "stale staging: exit $?"
grep -q "a staging folder of a run that was killed is left: '.*/\.st\.tmp-4194305-0'" err.txt || fail "stale staging: not named"
[ -d .st.tmp-4194305-0 ] || fail "stale staging: removed without --clean-staging"
grep -q "or go on with it: granvisc collapse --resume " err.txt || fail "stale staging: --resume not offered"
$G $RUN --t-end 0.01 --out st --force --clean-staging > out.txt 2> err.txt || fail "--clean-staging: exit $?"
grep -q "removed the staging folder of a run that was killed: " err.txt || fail "--clean-staging: not said"
no_staging

# wait until the run has staged its output folder (its handlers are in place by then), then 1 s
staged() { n=0; while [ -z "$(ls -a | grep -F ".$1.tmp-")" ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n+1)); done; sleep 1; }

# SIGHUP (a closed terminal) is handled like SIGTERM: the state written, exit 128 + 1
$G collapse --run --cell 0.02 --models dp --threads 1 --diagnostics profiles --t-end 100 --out hup > out.txt 2> err.txt &
pid=$!
staged hup
kill -HUP $pid
wait $pid
rc=$?
[ $rc -eq 129 ] || fail "SIGHUP: exit $rc, expected 129"
grep -q "interrupted (SIGHUP)" err.txt || fail "SIGHUP: message"
f=$(ls hup/vtk/dp_*_interrupted.vti 2> /dev/null | head -n 1); [ -s "$f" ] || fail "SIGHUP: no interrupted state"
no_staging

# Ctrl-C during the auto pilot run: exit 130 at once, no output, no staging folder
$G collapse --run --models auto --cell 0.02 --t-end 100 --threads 1 --out pilot > out.txt 2> err.txt &
pid=$!
staged pilot
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "SIGINT in the pilot: exit $rc, expected 130"
grep -q "interrupted (SIGINT): during the auto pilot run, before any output was written" err.txt || fail "pilot: message"
[ ! -e pilot ] || fail "pilot: an output folder"
no_staging
echo "all reliability checks passed"
