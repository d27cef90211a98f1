#!/usr/bin/env bash
# gdb stops a run at a chosen event, and the pretty-printers show the state
# the trace records for that event: `courier run --break-at-event N` under
# tools/gdb/courier.gdb stops in courier_debug_break with event == N; the
# robot's cell, the TraceEvent and the Simulation print as the --trace line
# of event N says, and the kernel's next pending EventKey prints, not
# earlier than event N; the schedule prints as `courier plan --json` would count it.
# courier.gdb turns `set print pretty` on, and on a copy of the binary without
# debug info says so plainly.
# Usage: gdb_test.sh GDB COURIER SOURCE_DIR
set -euo pipefail
gdb=$1 courier=$2 source_dir=$3
scenario=$source_dir/scenarios/default.yaml
event=40
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; echo "--- gdb output:"; cat "$work/gdb.out"; exit 1; }

# The reference: the trace line of event N, and the schedule, without gdb.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"  # LeakSanitizer cannot run under ptrace
"$courier" run "$scenario" --trace "$work/trace.jsonl" --json > "$work/run.json"
line=$(grep "^{\"event\":$event," "$work/trace.jsonl") || { echo "FAIL: no event $event in the trace"; exit 1; }
read -r time x y kind leg detail < <(python3 -c '
import json, sys
t = json.loads(sys.argv[1])
print(repr(float(t["time"])), t["robot"][0], t["robot"][1], t["kind"], t["leg"], t["detail"])' "$line")
read -r nlegs predicted < <(python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
print(len(r["legs"]), repr(float(r["predicted_completion"])))' "$work/run.json")

cat > "$work/commands.gdb" <<GDB
show print pretty
run
printf "BREAK event=%d\n", event
p context->execution->robot_.position_
p *context->entry
p context->execution->sim_
p *context->schedule
p context->execution->robot_.path_
p context->next
kill
GDB
timeout 120 "$gdb" -batch -nx -x "$source_dir/tools/gdb/courier.gdb" -x "$work/commands.gdb" \
  --args "$courier" run "$scenario" --break-at-event "$event" > "$work/gdb.out" 2>&1 ||
  fail "gdb exited with status $?"

out=$work/gdb.out
has() { grep -qF -- "$1" "$out" || fail "expected in gdb's output: $1"; }
has "Pretty formatting of structures is on."
grep -qF "has no debug info" "$out" && fail "courier.gdb says the binary has no debug info"
# -O2 and -O3 differ in how gdb shows the argument: event=40 or event=event@entry=40.
grep -qE "Breakpoint 1, courier_debug_break \(event=(event@entry=)?$event," "$out" ||
  fail "expected in gdb's output: Breakpoint 1, courier_debug_break (event=$event, ..."
has "BREAK event=$event"
has "= ($x, $y)"
has "= event $event: t=$time $kind leg $leg robot ($x, $y) \"$detail\""
has "= Simulation: now=$time executed=$event pending="
has "= pr1: $nlegs legs, $nlegs slices, tour improvement 0.0 (prefix 0), predicted completion $predicted"
grep -qE '= path of [0-9]+ cells: \(' "$out" || fail "expected a printed path"
# The key of the earliest event pending at the break (the handler of event N
# may still schedule an earlier one after its trace line).
next_time=$(grep -oE 'contained value\] = t=[0-9.e+-]+ kind=[0-9] \((slice_end|depart|move)\) id=#[0-9]+' "$out" |
  sed -E 's/.*t=([0-9.e+-]+) .*/\1/') || fail "expected the kernel's next EventKey"
python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) >= float(sys.argv[2]) else 1)' "$next_time" "$time" ||
  fail "the next event (t=$next_time) is before event $event (t=$time)"
# Without debug info courier.gdb says so plainly, naming what to build.
objcopy --strip-debug "$courier" "$work/courier-stripped"
timeout 120 "$gdb" -batch -nx -x "$source_dir/tools/gdb/courier.gdb" \
  --args "$work/courier-stripped" --version > "$work/gdb.out" 2>&1 || fail "gdb exited with status $?"
has "courier.gdb: this courier binary has no debug info (symbol courier_debug_break not found)"
has "build with tools/run"
echo "ok: stopped at event $event, t=$time, robot ($x, $y); a binary without debug info is named"
