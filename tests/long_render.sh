#!/usr/bin/env bash
# A long render: 10 minutes of video (18001 frames at 30 fps, 160x90 to keep
# CI time down). The output must play: ffprobe decodes and counts every frame.
set -euo pipefail
lksim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$lksim" render paper_case1_straight --set duration_s=600 --video "$work/long.mp4" --size 160x90 2>/dev/null
read -r duration frames < <(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=duration,nb_read_frames -of csv=p=0 "$work/long.mp4" | tr ',' ' ')
echo "10-minute render: $frames frames, $duration s"
[ "$frames" = "18001" ] || { echo "expected 18001 frames, ffprobe counted $frames" >&2; exit 1; }
python3 -c "import sys; d=float('$duration'); sys.exit(0 if abs(d - 600.0333) < 0.05 else 1)" || { echo "duration $duration" >&2; exit 1; }
