#!/usr/bin/env bash
# granvisc collapse --sweep-aspect --resume: a sweep stopped by --max-steps (every run at its
# budget) and one SIGKILLed after some of its runs finished, each resumed, end as the sweep never
# interrupted: sweep.svg byte for byte, sweep.json and the --json document but for the wall times
# (wall_s), sweep.txt but for its wall-time column and total line; the resumed sweep runs no
# finished collapse again (their states are not rewritten).
# Usage: collapse_resume_sweep.sh GRANVISC WORKDIR
set -u
G=$1
W=$2
rm -rf "$W" && mkdir -p "$W" && cd "$W" || exit 1
fail() { echo "FAIL: $*"; for f in */*.err; do [ -f "$f" ] && { echo "--- $f"; head -c 2000 "$f"; }; done; exit 1; }
RUN="collapse --sweep-aspect 0.5,1,2 --sweep-cells 4 --sweep-t-factor 2 --models dp,mn --sweep-workers 1 --threads 1"
RUN="$RUN --json"
RUN="$RUN --checkpoint-every 1e-9"

cat > compare.py << 'EOF'
import json, os, re, sys
ref, run = sys.argv[1], sys.argv[2]
def timeless(doc):
    doc.pop("wall_s", None)
    for p in doc.get("points", []):
        for r in p["runs"]:
            r.pop("wall_s", None)
    return doc
def files(d):
    return sorted(f for f in os.listdir(d))
if files(ref + "/out") != files(run + "/out"):
    sys.exit("files differ: %s, %s" % (files(ref + "/out"), files(run + "/out")))
for name in files(ref + "/out"):
    x, y = open(ref + "/out/" + name).read(), open(run + "/out/" + name).read()
    if name == "sweep.json":
        x, y = timeless(json.loads(x)), timeless(json.loads(y))
    if name == "sweep.txt":  # the wall_s column (before the status) and the total line
        def strip(t):
            t = re.sub(r"^total .*$", "", t, flags=re.M)
            return re.sub(r"[0-9.]+(\s+(completed|step limit|blow-up|error))", r"\1", t)
        x, y = strip(x), strip(y)
    if x != y:
        sys.exit("out/%s differs" % name)
x, y = timeless(json.load(open(ref + "/stdout.json"))), timeless(json.load(open(run + "/stdout.json")))
if x != y:
    sys.exit("the --json documents differ")
print("%s: %d files the same" % (run, len(files(ref + "/out"))))
EOF

mkdir ref && (cd ref && "$G" $RUN --out out > stdout.json 2> run.err) || fail "the reference sweep failed"
[ ! -e ref/out/restart ] || fail "a finished sweep keeps its restart state"
runs=$(python3 -c 'import json, sys; print(sum(len(p["runs"]) for p in json.load(open(sys.argv[1]))["points"]))' \
    ref/stdout.json)

# 1. every run stopped at 5 steps (exit 1), resumed with a budget as the reference's
mkdir steps && cd steps || exit 1
"$G" $RUN --max-steps 5 --out out > stopped.json 2> stopped.err
[ $? -eq 1 ] || fail "--max-steps 5: expected exit 1"
n=$(ls -d out/restart/run-* | wc -l)
[ "$n" -eq "$runs" ] || fail "--max-steps: $n run states, expected $runs"
"$G" collapse --resume out --max-steps 1000000 --json > stdout.json 2> resume.err || fail "--resume after --max-steps"
cd .. && python3 compare.py ref steps || fail "--max-steps then --resume"

# 2. SIGKILL once two runs have finished; the resumed sweep leaves their states alone
mkdir kill && cd kill || exit 1
finished() {  # F: the runs whose state holds a finished run (a study state with "finished" filled)
    F=0
    local f
    for f in .out.tmp-*/restart/run-*/state.json; do
        [ -e "$f" ] || continue
        grep -q '"finished": \[$' "$f" 2> /dev/null && F=$((F + 1))
    done
}
"$G" $RUN --out out > first.json 2> first.err &
pid=$!
n=0
while kill -0 $pid 2> /dev/null && [ $n -lt 3000 ]; do
    finished
    [ $F -ge 2 ] && break
    sleep 0.01
    n=$((n + 1))
done
[ $F -ge 2 ] || fail "the sweep ended before two runs finished"
kill -KILL $pid
wait $pid 2> /dev/null
d=$(ls -d .out.tmp-* | head -1)
[ -n "$d" ] || fail "killed: no staging folder"
# the wall times of the finished runs, as their states hold them: a run run again would differ
python3 - "$d" > finished.json << 'EOF'
import glob, json, sys
out = {}
for f in glob.glob(sys.argv[1] + "/restart/run-*/state.json"):
    st = json.load(open(f))["study"]
    if st["finished"]:
        out[int(f.split("/run-")[1].split("/")[0])] = st["finished"][0]["wall_s"]
print(json.dumps(out))
EOF
"$G" collapse --resume out --json > stdout.json 2> resume.err || fail "--resume of the killed sweep"
[ -z "$(ls -d .out.tmp-* 2> /dev/null)" ] || fail "a staging folder is left after the resume"
python3 - << 'EOF' || fail "a finished run was run again"
import json
done = json.load(open("finished.json"))
runs = [r for p in json.load(open("stdout.json"))["points"] for r in p["runs"]]  # a-major: the states' K
assert len(done) >= 2, done
for k, wall in done.items():
    got = runs[int(k)]["wall_s"]
    assert abs(got - wall) <= 1e-6 * wall, (k, wall, got)
EOF
cd .. && python3 compare.py ref kill || fail "SIGKILL then --resume"
echo "sweep: --max-steps and a SIGKILL after $F finished runs resumed, as the sweep never interrupted"
