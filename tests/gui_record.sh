#!/usr/bin/env bash
# The window's recording is in simulated time: `lksim-gui --record F --quit-at
# T` under Xvfb must quit by itself and leave an MP4 of T x 30 frames (+-2),
# counted by ffprobe, whatever frame rate the window managed (--speed 3 asks
# for more than it can draw: the recording sets its own pace), each frame its
# own moment: at most 5 % repeat the frame before (ffmpeg's framemd5). With
# --hide-panels the video is the whole window, and the recording's start and
# end are announced. Then --speed 10 without a recording: 20 simulated seconds
# in at most 2.5 s of wall time from the first frame (the window says).
set -euo pipefail
gui=$1
source "$(dirname "$0")/gui_test_setup.sh"  # $work; no leak check for the window under ASan
T=6
xvfb-run -a -s "-screen 0 1280x800x24" \
  timeout 120 "$gui" paper_case1_straight --size 640x400 --hide-panels --record "$work/rec.mp4" --quit-at $T --speed 3 2>"$work/stderr" \
  || { echo "gui_record: the window did not quit cleanly" >&2; cat "$work/stderr" >&2; exit 1; }
[ -s "$work/rec.mp4" ] || { echo "gui_record: no video written" >&2; exit 1; }
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/rec.mp4")
want=$((T * 30))
echo "gui_record: $frames frames for $T simulated seconds (want $want +-2)"
[ "$frames" -ge $((want - 2)) ] && [ "$frames" -le $((want + 2)) ]
# With the columns hidden the video is the whole window.
size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0:s=x "$work/rec.mp4")
[ "$size" = "640x400" ] || { echo "gui_record: the video is $size, not the window's 640x400" >&2; exit 1; }
# The start and the end of the recording were announced.
grep -q "recording to $work/rec.mp4" "$work/stderr" && grep -q "recording finished" "$work/stderr" \
  || { echo "gui_record: no notice of the recording's start and end" >&2; cat "$work/stderr" >&2; exit 1; }
# Slower than real time, the window said so (the frames still follow
# simulated time); keeping up, it did not. Within 10 % of real time either.
python3 - "$work/stderr" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"quit at t = [0-9.]+ s: ([0-9.]+) s simulated in ([0-9.]+) s of wall time", text)
assert m, "gui_record: no timing line from the recording run"
sim, wall = map(float, m.groups())
told = "real time: its frames follow simulated time" in text
print("gui_record: recorded %.2f s simulated in %.2f s of wall time; the pace %s" % (sim, wall, "told" if told else "not told"))
if wall > 1.1 * sim:
    assert told, "gui_record: the recording ran slower than real time and the window did not say"
if sim > 1.1 * wall:
    assert not told, "gui_record: the recording kept up and the window said it was slow"
PY
# No repeated frames: the MD5 of each decoded frame against the one before.
repeats=$(ffmpeg -v error -i "$work/rec.mp4" -f framemd5 - | awk '!/^#/ {if ($NF == last) n++; last = $NF} END {print n + 0}')
echo "gui_record: $repeats of $frames frames repeat the one before"
[ "$repeats" -le $((frames / 20)) ] || { echo "gui_record: more than 5 % of the frames repeat" >&2; exit 1; }
# 10x is 10x: the window reports the wall time from its first frame at --quit-at.
xvfb-run -a -s "-screen 0 1280x800x24" \
  timeout 120 "$gui" paper_case2_curve --size 1280x800 --speed 10 --quit-at 20 2>"$work/speed" \
  || { echo "gui_record: the 10x run did not quit cleanly" >&2; cat "$work/speed" >&2; exit 1; }
python3 - "$work/speed" <<'PY'
import re, sys
m = re.search(r"quit at t = ([0-9.]+) s: ([0-9.]+) s simulated in ([0-9.]+) s of wall time", open(sys.argv[1]).read())
assert m, "gui_record: no timing line from the 10x run"
t, sim, wall = map(float, m.groups())
print("gui_record: --speed 10: %.2f s simulated in %.2f s of wall time (%.1fx)" % (sim, wall, sim / wall))
assert t >= 20 - 1e-6 and wall <= 2.5, "gui_record: 20 s at 10x took %.2f s of wall time (more than 2.5)" % wall
PY
