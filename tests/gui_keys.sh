#!/usr/bin/env bash
# Keys that must act at once, on the real window under Xvfb (issue 12):
#  1. a quick Enter in a text field is kept: Ctrl+click the speed slider,
#     type 3, Enter, then 2: the speed setting is 3 and the camera is the top
#     one. Were Enter lost (ImGui 1.86 reads keys as held state once per
#     frame; the window feeds it one event per key per frame), the field
#     would still be open, the 2 typed into it (speed 32) and the camera
#     unchanged;
#  2. Esc quits within a second (measured 0.12 s).
# The slider's place comes from a first run's --layout-json, at the same size.
set -euo pipefail
gui=$1
source "$(dirname "$0")/gui_test_setup.sh"  # $work; no leak check for the window under ASan
cat > "$work/inner.sh" <<'INNER'
set -euo pipefail
gui=$1
work=$2
timeout 60 "$gui" paper_case1_straight --size 1280x800 --quit-at 0.3 --layout-json "$work/first.json" 2>/dev/null
read -r x y < <(python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['speed_slider']; print(int((r[0]+r[2])/2), int((r[1]+r[3])/2))" "$work/first.json")
"$gui" paper_case1_straight --size 1280x800 --layout-json "$work/after.json" 2>"$work/stderr" &
pid=$!
wid=$(xdotool search --sync --onlyvisible --name '^lksim - ' | head -1)
xdotool windowfocus --sync "$wid" || true
sleep 1.0
xdotool mousemove --sync "$x" "$y"
sleep 0.2
xdotool keydown ctrl; xdotool click 1; xdotool keyup ctrl
sleep 0.4
xdotool key ctrl+a; sleep 0.2
xdotool type 3; sleep 0.2
xdotool keydown --delay 0 Return keyup --delay 0 Return  # press and release within one frame
sleep 0.3
xdotool key 2
sleep 0.6
t0=$(date +%s.%N)
xdotool key Escape
for _ in $(seq 30); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then
  echo "gui_keys: Esc did not quit within 3 s (is a text field still open?)" >&2
  kill -TERM "$pid"; wait "$pid" || true
fi
wait "$pid" || true
t1=$(date +%s.%N)
python3 -c "import sys; dt=float(sys.argv[2])-float(sys.argv[1]); print(f'gui_keys: Esc to exit {dt:.2f} s'); sys.exit(0 if dt < 1.0 else 1)" "$t0" "$t1" \
  || { echo "gui_keys: Esc took a second or more to quit" >&2; exit 1; }
INNER
xvfb-run -a -s "-screen 0 1280x800x24" bash "$work/inner.sh" "$gui" "$work"
python3 - "$work/after.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["speed_factor"] - 3.0) < 1e-6, f"the typed speed was not applied: speed {d['speed_factor']}"
assert d["camera"] == "top", f"the 2 after Enter did not reach the window (camera {d['camera']}): Enter was lost"
print("gui_keys: Ctrl+click, 3, Enter set the speed to 3.0x; the 2 after it chose the top camera")
PY
