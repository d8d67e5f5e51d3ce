#!/usr/bin/env python3
"""Runs the shell commands of a tutorial exactly as the reader would type them.

Usage: run_tutorial.py BIN_DIR TUTORIAL.md

Every ```sh block of TUTORIAL.md, in order, runs in one bash script inside a fresh
temporary folder, with BIN_DIR (the build's programs, e.g. build/bin) first on PATH, so
that `swarmsim` is the build under test; files one block writes are there for the next.
The script stops at the first command that fails (bash -e) and the test fails with it.

Where the commands run: by default the folder is empty, as for a reader who works in
a folder of their own. A tutorial whose commands run from the root of the source tree
(`build/bin/swarmsim ...`, `.venv/bin/python ...`, `scenarios/...`) says so with the
line

    <!-- run_tutorial: source tree -->

and the folder then holds a symbolic link to every top-level entry of the source tree
(the folder two levels above TUTORIAL.md; not .git or runs), with `build` linking to
BIN_DIR's parent: the commands read the tree as written, and what they write (runs/...)
stays in the temporary folder.

Convention for commands that are meant to fail: a command that ends with the comment
`# exit N` must exit with exactly N (the tutorial shows what failing looks like), e.g.

    swarmsim check takeoff.yaml --baseline baseline.json   # exit 1

The comment must be on the command's own (last) line. Lines inside here-documents are
never taken for commands. Other fenced blocks (```text, ```json, ...) are not run.
Exit 0 if every command exited as the tutorial says, 1 otherwise (with the output).
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

EXPECTED_EXIT = re.compile(r"^(?P<command>.*\S)\s+#\s*exit\s+(?P<code>\d+)\s*$")
HEREDOC = re.compile(r"<<-?\s*['\"]?(?P<word>\w+)['\"]?")
SOURCE_TREE = re.compile(r"^<!--\s*run_tutorial:\s*source tree\s*-->\s*$", re.MULTILINE)
# Top-level entries of the source tree a source-tree tutorial does not see.
NOT_LINKED = {".git", "runs", "build"}


def shell_blocks(markdown):
    """The text of every ```sh fence, in order."""
    blocks, current = [], None
    for line in markdown.splitlines():
        if current is None and re.match(r"^```sh\s*$", line):
            current = []
        elif current is not None and line.startswith("```"):
            blocks.append(current)
            current = None
        elif current is not None:
            current.append(line)
    return blocks


def script(blocks):
    """One bash script of the blocks; `# exit N` commands checked for exit code N."""
    out = ["set -e"]
    heredoc_end = None
    for block in blocks:
        for line in block:
            if heredoc_end is not None:
                out.append(line)
                if line.strip() == heredoc_end:
                    heredoc_end = None
                continue
            m = EXPECTED_EXIT.match(line)
            if m:
                command, code = m.group("command"), m.group("code")
                out.append(f"rc=0; {command} || rc=$?")
                out.append(f'if [ "$rc" -ne {code} ]; then '
                           f'echo "run_tutorial: expected exit {code}, got $rc: {shell_quote_echo(command)}"; exit 1; fi')
                continue
            out.append(line)
            h = HEREDOC.search(line)
            if h:
                heredoc_end = h.group("word")
    return "\n".join(out) + "\n"


def shell_quote_echo(text):
    """`text` safe inside a double-quoted echo."""
    return re.sub(r'(["$`\\])', r"\\\1", text)


def link_source_tree(folder, source, build):
    """Links every top-level entry of `source` (but NOT_LINKED) into `folder`, and
    `folder`/build to `build`."""
    for entry in sorted(source.iterdir()):
        if entry.name not in NOT_LINKED:
            (folder / entry.name).symlink_to(entry)
    (folder / "build").symlink_to(build)


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    bin_dir, tutorial = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2])
    blocks = shell_blocks(tutorial.read_text())
    if not blocks:
        print(f"run_tutorial: {tutorial} has no ```sh block", file=sys.stderr)
        return 1
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}")
    with tempfile.TemporaryDirectory(prefix="swarmsim-tutorial-") as folder:
        if SOURCE_TREE.search(tutorial.read_text()):
            link_source_tree(pathlib.Path(folder), tutorial.resolve().parents[2], bin_dir.parent)
        result = subprocess.run(["bash", "-c", script(blocks)], cwd=folder, env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        print(result.stdout)
        print(f"run_tutorial: {tutorial} failed (exit {result.returncode})", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
