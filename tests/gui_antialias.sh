#!/usr/bin/env bash
# A screenshot (F12) is anti-aliased while the live view is not (issue 20):
# under Xvfb, the live window grabbed from the X display (ffmpeg's x11grab)
# against the F12 screenshot of the same paused moment. The measure: of the
# strong edges in the car's part of the view (a step of more than 60 grey
# levels across three pixels, along rows and columns), the share whose middle
# pixel is a blend (15 levels inside both sides). lksim render measured 1-2 %
# without MSAA and 38-45 % with 4x over a whole 1280x720 frame; here, where
# the trail and the lane marks add edges along pixel rows that no sampling
# blends, 2.7 % live and 16 % in the screenshot. Bounds: live under 8 %, the
# screenshot over 10 % and over 3x the live frame (the control).
set -euo pipefail
gui=$1
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] && cp "$work"/*.png "$KEEP"/; rm -rf "$work"' EXIT

cat > "$work/inner.sh" <<'INNER'
set -euo pipefail
gui=$1
work=$2
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"  # as in gui_smoke.sh: Mesa's DRI driver
"$gui" paper_case1_straight --size 960x600 --hide-panels --screenshot-dir "$work" 2>"$work/stderr" &
pid=$!
wid=$(xdotool search --sync --onlyvisible --name '^lksim - ' | head -1)
xdotool windowfocus --sync "$wid" || true
sleep 2.0
xdotool key space  # paused: the grab and the screenshot show one moment
sleep 0.8
ffmpeg -nostdin -loglevel error -f x11grab -video_size 960x600 -i "$DISPLAY" -frames:v 1 "$work/live.png"
xdotool key F12
sleep 1.0
kill -TERM "$pid"
wait "$pid" || true
INNER
xvfb-run -a -s "-screen 0 960x600x24" bash "$work/inner.sh" "$gui" "$work"

shot=$(ls "$work"/lksim_screenshot*.png 2>/dev/null | head -1)
[ -n "$shot" ] || { echo "gui_antialias: no screenshot written" >&2; cat "$work/stderr" >&2; exit 1; }
# Both as raw grey bytes (ffmpeg converts them alike), read with Python's standard library.
for f in live shot; do
  src=$work/live.png; [ $f = shot ] && src=$shot
  ffmpeg -nostdin -loglevel error -i "$src" -f rawvideo -pix_fmt gray "$work/$f.gray"
done
python3 - "$work/live.gray" "$work/shot.gray" 960 600 <<'PY'
import sys

W, H = int(sys.argv[3]), int(sys.argv[4])

def blended_share(path):
    g = open(path, "rb").read()
    assert len(g) == W * H, "%s: %d bytes, not %dx%d" % (path, len(g), W, H)
    x0, x1, y0, y1 = int(0.3 * W), int(0.7 * W), int(0.5 * H), int(0.95 * H)  # the car, clear of the HUD's boxes
    strong = blended = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            p = g[y * W + x]
            for a, b in ((g[y * W + x - 1], g[y * W + x + 1]), (g[(y - 1) * W + x], g[(y + 1) * W + x])):
                if abs(a - b) > 60:
                    strong += 1
                    if min(a, b) + 15 < p < max(a, b) - 15:
                        blended += 1
    assert strong > 200, "%s: only %d strong edges where the car should be" % (path, strong)
    return blended / strong

live, shot = blended_share(sys.argv[1]), blended_share(sys.argv[2])
print("gui_antialias: blended edge pixels: live view %.1f %%, screenshot %.1f %%" % (100 * live, 100 * shot))
assert live < 0.08, "the live view looks anti-aliased (%.1f %%): is --msaa on by default?" % (100 * live)
assert shot > 0.10 and shot > 3 * live, "the screenshot is not anti-aliased (%.1f %% blended edge pixels)" % (100 * shot)
PY
