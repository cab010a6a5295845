#!/usr/bin/env bash
# The window's recording is in simulated time: `lksim-gui --record F --quit-at
# T` under Xvfb must quit by itself and leave an MP4 of T x 30 frames (+-2),
# counted by ffprobe, whatever frame rate the window managed. At 3x speed a
# frame covers more than 1/30 s of simulated time, so one video frame per
# window frame would fall short: frames are repeated. With --hide-panels the
# video is the whole window, and the recording's start and end are announced.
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
