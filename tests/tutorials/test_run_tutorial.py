#!/usr/bin/env python3
"""The tutorial runner fails when a tutorial's command does not exit as written: a failing
command, a `# exit N` command with another exit code; and passes a tutorial whose
commands, here-documents and expected failures all hold. A source-tree tutorial reads
the tree and the build through their paths, and writes nothing into the tree."""
import pathlib
import subprocess
import sys
import tempfile

RUNNER = pathlib.Path(__file__).with_name("run_tutorial.py")

PASSES = """# A tutorial
Text.

```sh
cat > notes.txt <<'EOF'
false   # exit 0
EOF
grep -q false notes.txt
sh -c 'exit 3'   # exit 3
```

```text
output shown to the reader, not run: false
```

```sh
test -f notes.txt
```
"""


SOURCE_TREE = """<!-- run_tutorial: source tree -->
```sh
test -f scenarios/a.yaml
test -x build/bin/tool
mkdir -p runs/t && touch runs/t/out
```
"""


def run(markdown, check_tree=None):
    """The runner's exit code on `markdown`, as docs/tutorials/t.md of a source tree with
    scenarios/a.yaml and build/bin/tool; `check_tree(root)` then looks at the tree."""
    with tempfile.TemporaryDirectory() as folder:
        root = pathlib.Path(folder)
        (root / "docs" / "tutorials").mkdir(parents=True)
        (root / "scenarios").mkdir()
        (root / "scenarios" / "a.yaml").write_text("name: a\n")
        (root / "build" / "bin").mkdir(parents=True)
        (root / "build" / "bin" / "tool").write_text("#!/bin/sh\n")
        (root / "build" / "bin" / "tool").chmod(0o755)
        path = root / "docs" / "tutorials" / "t.md"
        path.write_text(markdown)
        code = subprocess.run([sys.executable, str(RUNNER), str(root / "build" / "bin"), str(path)],
                              capture_output=True, text=True).returncode
        return code if check_tree is None or check_tree(root) else -1


def main():
    failures = []
    if run(PASSES) != 0:
        failures.append("a tutorial whose commands exit as written fails")
    if run("```sh\ntrue\nfalse\n```\n") == 0:
        failures.append("a failing command passes")
    if run("```sh\ntrue   # exit 1\n```\n") == 0:
        failures.append("a `# exit 1` command that exits 0 passes")
    if run("no shell blocks\n") == 0:
        failures.append("a tutorial without commands passes")
    if run(SOURCE_TREE, lambda root: not (root / "runs").exists()) != 0:
        failures.append("a source-tree tutorial does not see the tree, or writes into it")
    if run(SOURCE_TREE.replace("<!-- run_tutorial: source tree -->\n", "")) == 0:
        failures.append("a tutorial without the source-tree line sees the tree")
    for f in failures:
        print(f"test_run_tutorial: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
