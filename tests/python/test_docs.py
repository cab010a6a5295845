# Every Python snippet in README.md and docs/*.md runs as written (issue:
# docs a newcomer can trust). A file's snippets run in order in one
# namespace, as a reader pastes them one after another, in a scratch folder.
# A snippet that cannot run here says so in the line before its fence:
#   <!-- not run: why -->
# (a cluster address, a window); it is still compiled, so a typo fails.
import glob
import os
import re

import pytest

SOURCE_DIR = os.environ.get("LKSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
FENCE = re.compile(r"(?P<before>[^\n]*)\n```python\n(?P<code>.*?)```", re.S)


def pages():
    found = [os.path.join(SOURCE_DIR, "README.md")] + sorted(glob.glob(os.path.join(SOURCE_DIR, "docs", "*.md")))
    return [p for p in found if "```python" in open(p, encoding="utf-8").read()]


def snippets(path):
    text = open(path, encoding="utf-8").read()
    for m in FENCE.finditer("\n" + text):
        line = text[: m.start("code")].count("\n") + 1
        yield line, m.group("code"), "<!-- not run:" in m.group("before")


def test_the_pages_have_snippets():
    # The test can fail: docs/python.md is full of them.
    assert any(p.endswith("python.md") for p in pages())


@pytest.mark.parametrize("path", pages(), ids=lambda p: os.path.relpath(p, SOURCE_DIR))
def test_every_snippet_runs(path, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__main__"}
    for line, code, skipped in snippets(path):
        where = "%s:%d" % (os.path.relpath(path, SOURCE_DIR), line)
        compiled = compile(code, where, "exec")
        if skipped:
            continue
        try:
            exec(compiled, namespace)
        except Exception as e:  # the snippet's own failure, named by its line
            raise AssertionError("%s: %s: %s" % (where, type(e).__name__, e)) from e
