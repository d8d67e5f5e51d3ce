"""Generates the LCM types of interface/lcmtypes into swarmsim/lcmtypes, then
hands over to setuptools (metadata lives in pyproject.toml).

lcm-gen writes `package swarmsim;` types as a Python package `swarmsim` that
refers to its own types as `swarmsim.<type>`; they are placed under
`swarmsim.lcmtypes` and those references are rewritten accordingly. Only the
module paths change: the fingerprints (the interface version) are the
constants lcm-gen computed from the .lcm files.
"""
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from setuptools import setup

HERE = Path(__file__).resolve().parent
TARGET = HERE / "src" / "swarmsim" / "lcmtypes"


def lcm_files():
    root = Path(os.environ.get("SWARMSIM_LCMTYPES_DIR", HERE / ".." / ".." / "interface" / "lcmtypes"))
    return sorted(root.glob("*.lcm"))


def generate():
    files = lcm_files()
    if not files:
        if (TARGET / "__init__.py").exists():
            return  # an sdist or a copy without the interface folder: keep what is there
        raise SystemExit("swarmsim: no .lcm files found (set SWARMSIM_LCMTYPES_DIR)")
    lcm_gen = shutil.which("lcm-gen")
    if lcm_gen is None:
        raise SystemExit("swarmsim: lcm-gen not found (Debian package liblcm-bin)")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([lcm_gen, "--python", "--ppath", tmp, *map(str, files)], check=True)
        shutil.rmtree(TARGET, ignore_errors=True)
        TARGET.mkdir(parents=True)
        for src in sorted((Path(tmp) / "swarmsim").glob("*.py")):
            text = src.read_text()
            text = re.sub(r"\bswarmsim\.(\w+_t)\b", r"swarmsim.lcmtypes.\1", text)
            (TARGET / src.name).write_text(text)


generate()
setup()
