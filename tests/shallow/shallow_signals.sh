#!/usr/bin/env bash
# Ctrl-C (SIGINT) and a scheduler's SIGTERM stop a long quasi-2D sweep (and a 1D run) within a
# step: exit code 128 + the signal, one line on stderr naming it and how far the sweep got, and
# no output: neither the --out folder nor its staging folder. Each run gets the signal 1 s after
# it started (its handlers are in place within milliseconds), long before it could end (the
# sweep at N_z = 256, N_x = 64 takes minutes, the 1D run at N_z = 2048 more).
# Usage: shallow_signals.sh GRANVISC WORKDIR
set -u
G=$1
W=$2
rm -rf "$W" && mkdir -p "$W" && cd "$W" || exit 1
fail() { echo "FAIL: $*"; for f in *.err; do [ -f "$f" ] && { echo "--- $f"; head -c 2000 "$f"; }; done; exit 1; }

check() {  # name signal expected-exit-code expected-text
    local name=$1 sig=$2 want=$3 text=$4 rc
    wait $pid
    rc=$?
    [ $rc -eq $want ] || fail "$name SIG$sig: exit $rc, expected $want"
    [ "$(wc -l < "$name.err")" -eq 1 ] || fail "$name SIG$sig: not one line on stderr"
    grep -q "interrupted (SIG$sig)" "$name.err" || fail "$name SIG$sig: the message does not name the signal"
    grep -q "$text" "$name.err" || fail "$name SIG$sig: the message does not say '$text'"
    [ ! -e "$name" ] || fail "$name SIG$sig: the --out folder was written"
    [ -z "$(ls -a | grep -F ".$name.tmp")" ] || fail "$name SIG$sig: staging folder left"
}

for sig in INT TERM; do
    "$G" shallow --eps 0.01,0.02,0.05 --nz 256 --nx 64 --out "sweep_$sig" > "sweep_$sig.out" 2> "sweep_$sig.err" &
    pid=$!
    sleep 1
    kill -$sig $pid
    if [ $sig = INT ]; then want=130; else want=143; fi
    check "sweep_$sig" $sig $want "runs of the sweep"
done
"$G" shallow --mode 1d --nz 2048 --out layer_INT > layer_INT.out 2> layer_INT.err &
pid=$!
sleep 1
kill -INT $pid
check layer_INT INT 130 "before any file was written"
echo "SIGINT and SIGTERM: the sweep and the 1D run stop within a step, exit 130 and 143, nothing written"
