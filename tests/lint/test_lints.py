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


class CheckDocsTest(unittest.TestCase):
    def make_tree(self, markdown):
        tmp = tempfile.TemporaryDirectory()
        self.addCleanup(tmp.cleanup)
        root = pathlib.Path(tmp.name)
        subprocess.run(["git", "init", "-q", str(root)], check=True)
        write(root, "docs/page.md", markdown)
        write(root, "core/src/a.cc", "// Adds two numbers.\nint Add(int a, int b) { return a + b; }\n")
        return root

    def test_clean_tree_passes(self):
        code, out = run_lint("check_docs.py", self.make_tree("# Page\n\nThe channel model.\n"))
        self.assertEqual((code, out), (0, ""))

    def test_issue_number_fails(self):
        code, out = run_lint("check_docs.py", self.make_tree("# Page\n\nDone in " + "issue 12.\n"))
        self.assertEqual(code, 1)
        self.assertIn("docs/page.md:3:", out)

    def test_history_in_a_code_comment_fails(self):
        root = self.make_tree("# Page\n")
        write(root, "core/src/b.cc", "// This " + "was replaced by a table.\nint b;\n")
        code, out = run_lint("check_docs.py", root)
        self.assertEqual(code, 1)
        self.assertIn("core/src/b.cc:1:", out)


class CheckLayersTest(unittest.TestCase):
    def make_tree(self, core_source):
        tmp = tempfile.TemporaryDirectory()
        self.addCleanup(tmp.cleanup)
        root = pathlib.Path(tmp.name)
        write(root, "core/include/swarmsim/core/vec.h", "struct Vec {};\n")
        write(root, "world/include/swarmsim/world/dem.h", '#include "swarmsim/core/vec.h"\n')
        write(root, "core/src/vec.cc", core_source)
        write(root, "algorithms/demo/src/descriptor.cc", 'void Describe(D& d) { d.name = "demo"; }\n')
        return root

    def test_downward_include_passes(self):
        code, out = run_lint("check_layers.py", self.make_tree('#include "swarmsim/core/vec.h"\n'))
        self.assertEqual((code, out), (0, ""))

    def test_upward_include_fails(self):
        code, out = run_lint("check_layers.py", self.make_tree('#include "swarmsim/world/dem.h"\n'))
        self.assertEqual(code, 1)
        self.assertIn("core/src/vec.cc:1: includes swarmsim/world/dem.h of world, above core", out)

    def test_interface_naming_a_module_fails(self):
        root = self.make_tree('#include "swarmsim/core/vec.h"\n')
        write(root, "interface/src/registry.cc", 'const char* kDefault = "demo";\n')
        code, out = run_lint("check_layers.py", root)
        self.assertEqual(code, 1)
        self.assertIn("interface/ names module 'demo'", out)


if __name__ == "__main__":
    unittest.main()
