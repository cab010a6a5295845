#!/usr/bin/env bash
# Retakes the window screenshots of docs/user-guide.md: lksim-gui itself
# under xvfb-run, driven by xdotool, its F12 screenshots renamed into
# docs/images/. Usage: tools/make_gui_screenshots.sh [build/bin/lksim-gui]
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
gui=${1:-$src/build/bin/lksim-gui}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shoot() {  # name, size, scenario, flags, keys before the shot (xdotool words), [seconds before the keys, 4]
  local name=$1 size=$2 scenario=$3 flags=$4 keys=$5 wait=${6:-4}
  mkdir -p "$work/$name"
  xvfb-run -a -s "-screen 0 1920x1080x24" bash -c "
    '$gui' $scenario --size $size $flags --screenshot-dir '$work/$name' 2>/dev/null &
    pid=\$!
    xdotool search --sync --onlyvisible --name '^lksim - ' >/dev/null
    sleep $wait
    $keys
    sleep 0.5; xdotool key F12; sleep 1
    kill \$pid; wait \$pid || true"
  mv "$work/$name"/lksim_screenshot_*.png "$src/docs/images/$name.png"
  echo "docs/images/$name.png"
}
shoot gui_chase 1280x800 paper_case2_curve --scripted ":" 5   # the scripted push, then lane keeping
shoot gui_top 1280x800 paper_case2_curve "" "xdotool key 2"
shoot gui_orbit_panels 1280x800 paper_case2_curve --open-panels \
  "xdotool key 3; xdotool mousemove 640 400 mousedown 3 mousemove 700 390 sleep 0.2 mousemove 820 380 mouseup 3"
shoot gui_small_1024x640 1024x640 paper_case1_straight --open-panels ":"
shoot gui_large_1920x1080 1920x1080 road_test_track --open-panels ":"
shoot gui_r79_chime 1280x800 r79_s_bends --scripted "sleep 21"   # the second intervention: R79 acoustic cue
shoot gui_elk_targets 1280x800 elk_two_targets --scripted ":" 2.6   # emergency lane keeping with an oncoming car and a motorcycle
shoot gui_front 1600x900 paper_case2_curve "--scripted --open-panels" ":" 5.5   # the README's frame
