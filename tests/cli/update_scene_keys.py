#!/usr/bin/env python3
"""Rewrite the scene-key tables of lib/scene/README.md from the binary's --scene-keys output.

    python3 tests/cli/update_scene_keys.py build/app/granvisc

The tables sit between the <!-- BEGIN scene-keys --> and <!-- END scene-keys --> markers; the
test "cli: every example scene resolves, and the README documents every scene key" checks them.
"""
import pathlib
import subprocess
import sys

binary = sys.argv[1]
readme = pathlib.Path(__file__).resolve().parents[2] / "lib" / "scene" / "README.md"
text = readme.read_text()
begin, end = "<!-- BEGIN scene-keys -->\n", "<!-- END scene-keys -->"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
blocks = []
for sub in ("element", "shallow", "collapse"):
    table = subprocess.run([binary, sub, "--scene-keys"], check=True, capture_output=True,
                           text=True).stdout.strip()
    blocks.append(f"### `{sub}` scene keys (`granvisc {sub} --scene-keys`)\n\n{table}\n")
readme.write_text(head + begin + "\n".join(blocks) + "\n" + end + tail)
