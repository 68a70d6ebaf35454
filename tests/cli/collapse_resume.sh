#!/usr/bin/env bash
# granvisc collapse --resume: a run stopped (--max-steps, SIGINT) or killed (SIGKILL, at several
# points, resumed and killed again) and resumed ends bitwise as the same run never interrupted:
# every file of the output folder byte for byte, summary.json and the --json document but for the
# wall times (runs[].wall_s, runs[].stage_wall_s). The refusals: no such run, a finished run, a
# folder without a state, another format version, a physics flag, --scene; another build's state
# warned about.
# Usage: collapse_resume.sh GRANVISC WORKDIR
set -u
G=$1
W=$2
rm -rf "$W" && mkdir -p "$W" && cd "$W" || exit 1
fail() { echo "FAIL: $*"; for f in */*.err; do [ -f "$f" ] && { echo "--- $f"; head -c 2000 "$f"; }; done; exit 1; }
# two models (the second starts from the first's end in the state), every diagnostic, write times
RUN="collapse --run --cell 0.01 --t-end 0.15 --write-times 0.03,0.06,0.09,0.12 --models dp,mn --threads 1 --json"
RUN="$RUN --checkpoint-every 1e-9"  # a state after every step: the kills land anywhere

# compare.py REF RUN: every file of REF/out and RUN/out (and stdout.json) the same, the wall times aside
cat > compare.py << 'EOF'
import json, os, sys
ref, run = sys.argv[1], sys.argv[2]
def files(d):
    out = set()
    for root, dirs, fs in os.walk(d):
        out |= {os.path.relpath(os.path.join(root, f), d) for f in fs}
    return out
def timeless(doc):
    for r in doc.get("runs", []):
        r.pop("wall_s", None)
        r.pop("stage_wall_s", None)
    return doc
a, b = files(ref + "/out"), files(run + "/out")
if a != b:
    sys.exit("files differ: only in the reference %s, only in the resumed %s" % (sorted(a - b), sorted(b - a)))
for f in sorted(a):
    x, y = open(ref + "/out/" + f, "rb").read(), open(run + "/out/" + f, "rb").read()
    if f == "summary.json":
        x, y = timeless(json.loads(x)), timeless(json.loads(y))
    if x != y:
        sys.exit("out/%s differs" % f)
x, y = timeless(json.load(open(ref + "/stdout.json"))), timeless(json.load(open(run + "/stdout.json")))
if x != y:
    sys.exit("the --json documents differ")
print("%s: %d files the same" % (run, len(a)))
EOF

mkdir ref && (cd ref && "$G" $RUN --out out > stdout.json 2> run.err) || fail "the reference run failed"
[ ! -e ref/out/restart ] || fail "a finished run keeps its restart state"

# 1. stopped by --max-steps (in the first model), resumed with a budget as the reference's
mkdir steps && cd steps || exit 1
"$G" $RUN --max-steps 9 --out out > stopped.json 2> stopped.err
[ $? -eq 1 ] || fail "--max-steps 9: expected exit 1"
[ -s out/restart/state.json ] || fail "--max-steps: no restart state"
"$G" collapse --resume out --max-steps 1000000 --json > stdout.json 2> resume.err || fail "--resume after --max-steps"
cd .. && python3 compare.py ref steps || fail "--max-steps then --resume"

# 2. SIGINT, then SIGKILL at several points of the resumed runs (each after a few more states)
mkdir kill && cd kill || exit 1
staging() { ls -d .out.tmp-* 2> /dev/null | head -1; }
# K: the number of the last state process $1 wrote into its staging folder (restart/state-PID-K.bin,
# K from 0; -1: none), found without a fork (a loaded machine forks slowly, the run steps fast)
last_state() {
    K=-1
    local f n
    for f in .out.tmp-*/restart/state-"$1"-*.bin; do
        [ -e "$f" ] || continue
        n=${f##*-}
        n=${n%.bin}
        [ "$n" -gt "$K" ] && K=$n
    done
}
# wait until process $1 has written its state number $2, or ended (false)
wait_states() {
    local n=0
    while kill -0 "$1" 2> /dev/null && [ $n -lt 3000 ]; do
        last_state "$1"
        [ "$K" -ge "$2" ] && return 0
        sleep 0.01
        n=$((n + 1))
    done
    return 1
}
"$G" $RUN --out out > first.json 2> first.err &
pid=$!
wait_states $pid 3 || fail "the first run wrote no 3 states"
kill -INT $pid
wait $pid
[ $? -eq 130 ] || fail "SIGINT: expected exit 130"
[ -s out/restart/state.json ] || fail "SIGINT: no restart state in out"
kills=0
for after in 2 4 7 11 16 22 29; do
    "$G" collapse --resume out --json > stdout.json 2> resume.err &
    pid=$!
    if wait_states $pid $after; then
        kill -KILL $pid
        wait $pid 2> /dev/null
        kills=$((kills + 1))
        [ ! -e out ] || fail "killed: the folder is still 'out' (expected it staged)"
        [ -n "$(staging)" ] || fail "killed: no staging folder left to resume"
    else
        wait $pid || fail "a resumed run (to be killed after $after states) failed"
        break
    fi
done
[ $kills -ge 3 ] || fail "only $kills kills landed (expected at least 3: the runs are too short?)"
if [ -n "$(staging)" ]; then
    "$G" collapse --resume out --json > stdout.json 2> resume.err || fail "the last --resume"
fi
[ -z "$(staging)" ] || fail "a staging folder is left after the last resume"
cd .. && python3 compare.py ref kill || fail "SIGINT and $kills SIGKILLs, each resumed"

# 3. refusals: exit 2, one line on stderr naming the folder and what was expected
refused() {  # refused WHAT EXPECTED-TEXT ARGS...
    local what=$1 text=$2
    shift 2
    "$G" "$@" > refused.out 2> refused.err
    local rc=$?
    [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2"
    [ "$(wc -l < refused.err)" -eq 1 ] || fail "$what: not one line on stderr: $(cat refused.err)"
    grep -qF -- "$text" refused.err || fail "$what: stderr lacks '$text': $(cat refused.err)"
    [ ! -s refused.out ] || fail "$what: something on stdout"
}
refused "no such run" "--resume 'nothing': no such folder" collapse --resume nothing
refused "a finished run" "--resume 'ref/out': a finished run" collapse --resume ref/out
mkdir empty
refused "a folder without a state" "--resume 'empty': no restart state" collapse --resume empty
"$G" $RUN --max-steps 3 --out other > /dev/null 2>&1
cp -r other other2
python3 -c 'import json, sys; p = sys.argv[1]; j = json.load(open(p)); j["version"] = 99; json.dump(j, open(p, "w"))' \
    other2/restart/state.json
refused "another format version" "format version 99: expected version 1" collapse --resume other2
refused "a physics flag" "--resume 'other': --cell cannot be given" collapse --resume other --cell 0.02
refused "--scene" "--resume 'other': --scene cannot be given" collapse --resume other --scene x.json
[ -s other/restart/state.json ] || fail "a refused resume touched the run"
# a state of another build: resumed, with a warning (here at once stopped again by its budget)
python3 -c 'import json, sys; p = sys.argv[1]; j = json.load(open(p)); j["granvisc"]["commit"] = "x"; json.dump(j, open(p, "w"))' \
    other/restart/state.json
"$G" collapse --resume other --max-steps 3 > other.out 2> other.err
[ $? -eq 1 ] || fail "another build's state, --max-steps 3: expected exit 1 (the budget spent)"
grep -q "warning: --resume 'other': the state was written by granvisc .*\"commit\":\"x\"" other.err ||
    fail "another build's state: no warning: $(cat other.err)"
echo "--max-steps, SIGINT and $kills SIGKILLs resumed: bitwise the uninterrupted run; refusals: exit 2"
