#!/usr/bin/env bash
# Runs every shell example of README.md and docs/*.md as written (issue:
# docs a newcomer can trust): the fenced ```sh blocks right after a line
#   <!-- example -->
# one command at a time (a line ending in "\" goes on), in a scratch folder
# that sees the checkout's build/, assets/, docs/ and tools/ as a user's
# does from the repository's root; out/ is the scratch folder's own. A
# command that must not run here ends in "# not run: why". Fails, naming the
# page and line, on the first command that exits non-zero.
# usage: tests/docs_examples.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
source_dir=$1 build_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
ln -s "$build_dir" "$scratch/build"
for d in assets docs tools; do ln -s "$source_dir/$d" "$scratch/$d"; done
mkdir -p "$scratch/out"
ran=0
for page in "$source_dir/README.md" "$source_dir"/docs/*.md; do
  rel=${page#"$source_dir"/}
  # page line, then the command (continuations joined), one per record.
  while IFS=$'\t' read -r line command; do
    [ -z "$command" ] && continue
    ran=$((ran + 1))
    if ! (cd "$scratch" && bash -c "$command") >"$scratch/last.log" 2>&1; then
      echo "docs_examples: $rel:$line failed: $command" >&2
      tail -5 "$scratch/last.log" >&2
      exit 1
    fi
  done < <(awk -v OFS='\t' '
    /^<!-- example -->$/ { armed = 1; next }
    armed && /^```(sh|bash)$/ { inside = 1; armed = 0; next }
    { armed = 0 }
    inside && /^```/ { inside = 0; next }
    inside {
      text = $0
      if (pending != "") { cmd = cmd " " text } else { cmd = text; start = NR }
      if (text ~ /\\$/) { sub(/\\$/, "", cmd); pending = 1; next }
      pending = ""
      if (cmd ~ /# not run/ || cmd ~ /^[[:space:]]*(#|$)/) next
      print start, cmd
    }' "$page")
done
if [ "$ran" -eq 0 ]; then
  echo "docs_examples: no example block found (is the marker still there?)" >&2
  exit 1
fi
echo "docs_examples: $ran commands ran as written"
