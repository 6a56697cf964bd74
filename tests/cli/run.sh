# wagonsim run: the JSON summary's keys, the CSV log, exit codes for bad input, SIGTERM (143 with
# the log kept), and --play's refusal without a terminal. Short runs: run.duration=1.5s.
. "$(dirname "$0")/lib.sh" "$1"

expect 0 "run json" -- "$WS" run scenarios/default.yaml --json --set run.duration=1.5s -o "$tmp/a.csv"
for k in '"elements"' '"side_bearer_max"' '"nest_compression_max"' '"stops_in_steady_curve"' '"duration"' '"steps"' '"dt"' '"wall"' '"rtf"' '"steady"' '"s_from"' '"s_to"' '"P_outer"' '"Q_inner"' '"aoa"' '"max"' '"QP"' '"dPP"' '"H"'; do
    has "$tmp/out" "$k" "json key $k"
done
head -1 "$tmp/a.csv" | grep -q '^# P0 = 230044.5 N ' || { echo "FAIL: P0 line"; fails=$((fails+1)); }
grep -v '^#' "$tmp/a.csv" | head -1 | grep -q '^t,s,v,' || { echo "FAIL: csv header"; fails=$((fails+1)); }
[ "$(wc -l < "$tmp/a.csv")" -ge 150 ] || { echo "FAIL: csv rows"; fails=$((fails+1)); }
# the same inputs give the same bytes
"$WS" run scenarios/default.yaml --quiet --set run.duration=1.5s -o "$tmp/b.csv" > /dev/null
cmp -s "$tmp/a.csv" "$tmp/b.csv" || { echo "FAIL: two runs differ"; fails=$((fails+1)); }
expect 2 "run bad rate" -- "$WS" run scenarios/default.yaml --rate 10m; has "$tmp/err" "--rate: '10m' is a length" "rate unit"
expect 2 "run pace without play" -- "$WS" run scenarios/default.yaml --pace 2; has "$tmp/err" "--pace goes with --play" "pace"
expect 2 "run play without terminal" -- "$WS" run scenarios/default.yaml --play; has "$tmp/err" "--play needs a terminal" "play tty"
expect 2 "run slow" -- "$WS" run scenarios/default.yaml --set speed=0.1m/s; has "$tmp/err" "at least 0.5 m/s" "speed"
# SIGTERM: exit 143, the log so far kept under its name, no temporary file left
# (a long curve, and the signal sent once the run is stepping, whatever the machine's speed)
"$WS" run scenarios/default.yaml --quiet --set track.curve=40000m -o "$tmp/sig.csv" > /dev/null 2> "$tmp/sigerr" &
pid=$!
for _ in $(seq 1 200); do
    ls "$tmp"/sig.csv.tmp.* > /dev/null 2>&1 && [ -s "$(ls "$tmp"/sig.csv.tmp.* | head -1)" ] && break
    sleep 0.1
done
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
[ "$rc" -eq 143 ] || { echo "FAIL: SIGTERM exit $rc, want 143"; fails=$((fails+1)); }
grep -q "stopped by signal 15" "$tmp/sigerr" || { echo "FAIL: no stop message"; fails=$((fails+1)); }
[ -s "$tmp/sig.csv" ] || { echo "FAIL: log not kept"; fails=$((fails+1)); }
ls "$tmp"/sig.csv.tmp.* > /dev/null 2>&1 && { echo "FAIL: temporary file left"; fails=$((fails+1)); }
tail -1 "$tmp/sig.csv" | grep -q '^# INCOMPLETE: stopped at t = ' || { echo "FAIL: the stopped log's last line"; tail -1 "$tmp/sig.csv" | cut -c1-80; fails=$((fails+1)); }
# assess: a stopped run's log is not assessable as a finished run
expect 0 "assess the stopped log" -- "$WS" assess "$tmp/sig.csv" --json
has "$tmp/out" '"verdict": "n/a"' "no verdict on a stopped run"
has "$tmp/out" '"pass": false' "a stopped run does not pass"
# Wheelsets, wheels and bogies are numbered from 1 everywhere. A run of one step has one sample
# (the wagon is set down in the settling phase before it): its maxima name wheelsets 1..4, never
# the "wheel 0L" / "wheelset": 0 of a maximum that no sample set (without a set-down sample the
# text says "none" and the JSON has no wheelset: steady.c, cmd_run.c).
expect 0 "compliant rails at 2 ms" -- "$WS" run scenarios/default.yaml --quiet --set run.duration=0.1s --set track.rail_ky=32MN/m --set run.dt=2ms -o "$tmp/c2.csv"
has "$tmp/err" "warning: run.dt = 2 ms on compliant rails (track.rail_ky = 32 MN/m)" "compliant rails' step warning"
expect 0 "compliant rails at their default step" -- "$WS" run scenarios/default.yaml --quiet --set run.duration=0.1s --set track.rail_ky=32MN/m -o "$tmp/c1.csv"
if grep -q "warning" "$tmp/err"; then echo "FAIL: a warning at the compliant rails' default step"; fails=$((fails+1)); fi
expect 0 "run of one step" -- "$WS" run scenarios/default.yaml --quiet --set run.duration=2ms -o "$tmp/one.csv"
has "$tmp/out" "simulated in 1 step of 0.002 s" "one step: singular"
grep -Eq 'wheel(set)? 0|bogie 0' "$tmp/out" && { echo "FAIL: a wheelset, wheel or bogie 0"; cat "$tmp/out"; fails=$((fails+1)); }
expect 0 "run of one step --json" -- "$WS" run scenarios/default.yaml --quiet --json --set run.duration=2ms -o "$tmp/one.csv"
grep -Eq '"(wheelset|bogie)": 0' "$tmp/out" && { echo "FAIL: JSON wheelset or bogie 0"; fails=$((fails+1)); }
# a free wheelset on tangent track: every wheelset and wheel it names is 1
expect 0 "free wheelset" -- "$WS" run scenarios/tangent.yaml --quiet --set vehicle=free-wheelset --set run.duration=1s -o "$tmp/fw.csv"
grep -Eq 'wheel(set)? [02-9]' "$tmp/out" && { echo "FAIL: a free wheelset's wheel other than 1"; cat "$tmp/out"; fails=$((fails+1)); }
# a steady window holding one sample (output every 12 m from the clock start at 30 m/s, the
# window from 30 m after it to the run's end 39 m after it): "1 sample", not "1 samples"
expect 0 "run: one sample in the window" -- "$WS" run scenarios/default.yaml --quiet --set speed=30m/s --set load.cg.y=100mm \
    --set track.radius=inf --set track.cant=0mm --set run.duration=1.3s --set run.rate=2.5Hz -o "$tmp/one_window.csv"
has "$tmp/out" "m (1 sample); outer" "one sample in the window: singular"
# The bogie elements in words and in JSON are one list (cmd_run.c element_maxima, engaged_stops):
# with the cargo 250 mm to the left both centre plates tip and left side bearers go solid; the text
# names the same stops in the same order with the same shares, and the same largest values.
expect 0 "run: cargo off centre" -- "$WS" run scenarios/default.yaml --quiet --set load.cg.y=250mm -o "$tmp/off.csv"
cp "$tmp/out" "$tmp/off.txt"
expect 0 "run: cargo off centre --json" -- "$WS" run scenarios/default.yaml --quiet --json --set load.cg.y=250mm -o "$tmp/off.csv"
python3 - "$tmp/off.txt" "$tmp/out" <<'PY' || { echo "FAIL: the bogie elements' text and JSON differ"; grep -A1 "bogie elements" "$tmp/off.txt"; fails=$((fails+1)); }
import json, sys
text = open(sys.argv[1]).read()
el = json.load(open(sys.argv[2]))["elements"]
words = {"side bearer solid": ("side bearer", "solid"), "spring nest solid": ("spring nest", "solid"),
         "gib": ("gib", "engaged"), "centre plate tipped": ("centre plate", "tipped")}
stops = [f'{words[x["stop"]][0]} {x["bogie"]}{" " + x["side"] if "side" in x else ""} {words[x["stop"]][1]} {100 * x["share"]:.0f} %'
         for x in el["stops_in_steady_curve"]]
assert any(x["stop"] == "centre plate tipped" for x in el["stops_in_steady_curve"]), "no plate tipped"
assert all(x.get("side", "left") == "left" for x in el["stops_in_steady_curve"]), "a right-hand stop"
assert "  stops in the steady curve: " + ", ".join(stops) + "\n" in text, stops
sb, xn = el["side_bearer_max"], el["nest_compression_max"]
line = (f'  bogie elements: largest side bearer force {sb["force"] / 1e3:.1f} kN (bogie {sb["bogie"]} {sb["side"]}, s = {sb["s"]:.1f} m); '
        f'largest nest compression {xn["travel"] * 1e3:.1f} mm (bogie {xn["bogie"]} {xn["side"]}, s = {xn["s"]:.1f} m); '
        f'body-to-bolster roll up to {el["body_bolster_roll_max"] * 1e3:.1f} mrad\n')
assert line in text, line
PY
# A track too short for a steady window (a 20 m curve: the window would start 30 m after the
# whole wagon is in it): the summary says there is none, not a zero-length "s = X .. X m" window;
# the JSON's window is null, and compare refuses with the reason.
SHORT=(--set track.tangent=10m --set track.transition=20m --set track.curve=20m)
expect 0 "run on a short track" -- "$WS" run scenarios/default.yaml --quiet "${SHORT[@]}" -o "$tmp/short.csv"
has "$tmp/out" "the track has no steady window" "no steady window on a short track"
# the reason states the whole rule (sim/run.c), the clock start's limit and the run's end with it
has "$tmp/out" "30 m after the whole wagon is in the longest circular curve" "no window: the curve's rule"
has "$tmp/out" "no earlier than 30 m after where the clock starts after the settling" "no window: the clock start's limit"
has "$tmp/out" "or where the run ends at the track's end or run.duration" "no window: the run's end"
grep -Eq 's = ([0-9.]+) \.\. \1 m' "$tmp/out" && { echo "FAIL: a zero-length steady window"; cat "$tmp/out"; fails=$((fails+1)); }
expect 0 "run on a short track --json" -- "$WS" run scenarios/default.yaml --quiet --json "${SHORT[@]}" -o "$tmp/short.csv"
has "$tmp/out" '"s_from": null' "JSON: no steady window"
expect 3 "compare on a short track" -- "$WS" compare scenarios/default.yaml "${SHORT[@]}"
has "$tmp/err" "the track has no steady window" "compare: no steady window"
has "$tmp/err" "no earlier than 30 m after where the clock starts" "compare: the clock start's limit"
# Compliant rails: the summary gives the largest rail yield and gauge widening against the track's
# limits (3 mm per rail, 6.35 mm of gauge), from the log's ry columns: the text, the JSON and the
# log agree (the log's 9 digits: 1e-8 relative); a rigid-rail run prints none of it.
expect 0 "run: compliant rails" -- "$WS" run scenarios/default.yaml --quiet --set track.rail_ky=32MN/m -o "$tmp/ky.csv"
has "$tmp/out" "compliant rails (32 MN/m per wheel)" "compliant rails: the rails' line"
grep -qE "^  yield +0\.[0-9]+ mm at wheel [1-4][LR] .* limit 3\.000 mm .*: ok$" "$tmp/out" || { echo "FAIL: rail yield line"; grep -A2 "compliant rails" "$tmp/out"; fails=$((fails+1)); }
grep -qE "^  gauge +[0-9.]+ mm at wheelset [1-4] .* limit 6\.350 mm .*: ok$" "$tmp/out" || { echo "FAIL: gauge widening line"; fails=$((fails+1)); }
expect 0 "run: compliant rails --json" -- "$WS" run scenarios/default.yaml --quiet --json --set track.rail_ky=32MN/m -o "$tmp/ky.csv"
python3 - "$tmp/out" "$tmp/ky.csv" <<'PY' || { echo "FAIL: compliant rails: JSON against the log"; fails=$((fails+1)); }
import csv, json, sys
m = json.load(open(sys.argv[1]))["max"]
rows = [r for r in csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#"))]
down = [r for r in rows if sum(abs(float(r["P%d%s" % (i, k)])) for i in range(1, 5) for k in "LR") > 0]
ry = max(abs(float(r["ry%d%s" % (i, k)])) for r in down for i in range(1, 5) for k in "LR")
gw = max(float(r["ry%dL" % i]) + float(r["ry%dR" % i]) for r in down for i in range(1, 5))
assert abs(m["rail_yield"]["value"] - ry) <= 1e-8 * ry and m["rail_yield"]["verdict"] == "ok", (m["rail_yield"], ry)
assert abs(m["gauge_widening"]["value"] - gw) <= 1e-8 * gw and m["gauge_widening"]["limit"] == 0.00635, (m["gauge_widening"], gw)
assert 0 < ry < 3e-3
PY
expect 0 "run: rigid rails" -- "$WS" run scenarios/default.yaml --quiet --json --set run.duration=0.5s -o "$tmp/rig.csv"
grep -q "rail_yield" "$tmp/out" && { echo "FAIL: rigid rails report a rail yield"; fails=$((fails+1)); }
finish
