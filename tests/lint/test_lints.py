#!/usr/bin/env python3
"""Proves that each lint can fail: check_docs.py and check_layers.py run on small
temporary source trees, one clean (exit 0) and one with a finding (exit 1 and the
offending file named in the output).

Usage: test_lints.py   (a unittest program; CTest runs it as lint_selftest)
"""
import pathlib
import subprocess
import sys
import tempfile
import unittest

LINT_DIR = pathlib.Path(__file__).resolve().parent


def run_lint(script, root):
    """(exit code, stdout) of tests/lint/<script> run on the tree at `root`."""
    done = subprocess.run([sys.executable, str(LINT_DIR / script), str(root)],
                          capture_output=True, text=True)
    return done.returncode, done.stdout


def write(root, relative, text):
    path = root / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


class LintTest(unittest.TestCase):
    """A lint (`script`) run on temporary source trees."""
    script = ""

    def tree(self, files, git=False):
        """A temporary tree (removed after the test) holding `files` ({relative path: text});
        a git repository if `git`."""
        tmp = tempfile.TemporaryDirectory()
        self.addCleanup(tmp.cleanup)
        root = pathlib.Path(tmp.name)
        if git:
            subprocess.run(["git", "init", "-q", str(root)], check=True)
        for relative, text in files.items():
            write(root, relative, text)
        return root

    def assert_passes(self, root):
        self.assertEqual(run_lint(self.script, root), (0, ""))

    def assert_finds(self, root, finding):
        code, out = run_lint(self.script, root)
        self.assertEqual(code, 1)
        self.assertIn(finding, out)


class CheckDocsTest(LintTest):
    script = "check_docs.py"

    def make_tree(self, markdown):
        return self.tree({
            "docs/page.md": markdown,
            "core/src/a.cc": "// Adds two numbers.\nint Add(int a, int b) { return a + b; }\n",
        }, git=True)

    def test_clean_tree_passes(self):
        self.assert_passes(self.make_tree("# Page\n\nThe channel model.\n"))

    def test_issue_number_fails(self):
        self.assert_finds(self.make_tree("# Page\n\nDone in " + "issue 12.\n"), "docs/page.md:3:")

    def test_history_in_a_code_comment_fails(self):
        root = self.make_tree("# Page\n")
        write(root, "core/src/b.cc", "// This " + "was replaced by a table.\nint b;\n")
        self.assert_finds(root, "core/src/b.cc:1:")


class CheckLayersTest(LintTest):
    script = "check_layers.py"

    def make_tree(self, core_source):
        return self.tree({
            "core/include/swarmsim/core/vec.h": "struct Vec {};\n",
            "world/include/swarmsim/world/dem.h": '#include "swarmsim/core/vec.h"\n',
            "core/src/vec.cc": core_source,
            "algorithms/demo/src/descriptor.cc": 'void Describe(D& d) { d.name = "demo"; }\n',
        })

    def test_downward_include_passes(self):
        self.assert_passes(self.make_tree('#include "swarmsim/core/vec.h"\n'))

    def test_upward_include_fails(self):
        self.assert_finds(self.make_tree('#include "swarmsim/world/dem.h"\n'),
                          "core/src/vec.cc:1: includes swarmsim/world/dem.h of world, above core")

    def test_interface_naming_a_module_fails(self):
        root = self.make_tree('#include "swarmsim/core/vec.h"\n')
        write(root, "interface/src/registry.cc", 'const char* kDefault = "demo";\n')
        self.assert_finds(root, "interface/ names module 'demo'")


if __name__ == "__main__":
    unittest.main()
