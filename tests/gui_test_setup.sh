# Sourced by the window's Xvfb tests (gui_*.sh): a scratch folder $work,
# removed on exit, and no leak check for the window process under the
# sanitizer build. Mesa's DRI driver (swrast, a system library) is
# dlclose'd by GLX before exit, so its allocations are reported from an
# "<unknown module>" that no suppression can name; ASan's memory-error checks
# and UBSan stay on, and the window's own logic is leak-checked in lksim_render_tests.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
