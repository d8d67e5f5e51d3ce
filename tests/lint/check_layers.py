#!/usr/bin/env python3
"""Layers point only down: fails if a component includes a header of a component
beside or above it, or if interface/ names an algorithm module.

The layers, lowest first (docs/development.md, "Layout and layers"):

    core  <  world  <  interface  <  vision  <  engine, netsim  <  algorithms  <  cli

A component may include its own headers and those of every lower layer; engine and
netsim sit beside each other and include neither the other. bindings/, tests/ and
bench/ sit on top and may include anything. A header belongs to the component whose
include/ folder holds it; the LCM types generated from interface/lcmtypes belong to
interface.

Usage: check_layers.py [SOURCE_DIR]   (exit 1 and one line per violation)
"""
import pathlib
import re
import sys

LAYERS = [["core"], ["world"], ["interface"], ["vision"], ["engine", "netsim"], ["algorithms"],
          ["cli"]]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}
SOURCES = (".cc", ".h", ".hpp", ".cpp")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](swarmsim/[^">]+)[">]', re.M)


def header_owners(root):
    """Maps an include path such as 'swarmsim/engine/swarm.h' to its component."""
    owners = {}
    for component in RANK:
        for include_dir in (root / component).glob("**/include"):
            for header in include_dir.glob("swarmsim/**/*"):
                if header.is_file():
                    owners[str(header.relative_to(include_dir))] = component
    for lcm in (root / "interface" / "lcmtypes").glob("*.lcm"):
        owners[f"swarmsim/{lcm.stem}.hpp"] = "interface"
    owners["swarmsim/interface/version.h"] = "interface"
    return owners


def strip_comments(text):
    """C++ text without comments (string literals kept)."""
    pattern = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\])*"', re.S)
    return pattern.sub(lambda m: m.group(0) if m.group(0).startswith('"') else " ", text)


def module_names(root):
    names = set()
    for descriptor in root.glob("algorithms/*/src/descriptor.cc"):
        names.update(re.findall(r'\bd\.name\s*=\s*"([a-z_0-9]+)"', descriptor.read_text()))
    return names


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    owners = header_owners(root)
    problems = []
    for component, rank in RANK.items():
        for path in sorted((root / component).glob("**/*")):
            if path.suffix not in SOURCES or not path.is_file():
                continue
            text = path.read_text(errors="replace")
            for line_no, line in enumerate(text.splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                owner = owners.get(m.group(1))
                if owner is None or owner == component:
                    continue
                if RANK[owner] >= rank:
                    where = "beside" if RANK[owner] == rank else "above"
                    problems.append(f"{path.relative_to(root)}:{line_no}: includes {m.group(1)} of "
                                    f"{owner}, {where} {component}")
    names = module_names(root)
    literal = re.compile(r'"(' + "|".join(sorted(names)) + r')"|\b(' + "|".join(sorted(names)) +
                         r')::') if names else None
    for path in sorted((root / "interface").glob("**/*")):
        if literal is None or path.suffix not in SOURCES or not path.is_file():
            continue
        code = strip_comments(path.read_text(errors="replace"))
        for line_no, line in enumerate(code.splitlines(), 1):
            m = literal.search(line)
            if m:
                problems.append(f"{path.relative_to(root)}:{line_no}: interface/ names module "
                                f"'{m.group(1) or m.group(2)}'")
    for p in problems:
        print(p)
    if not names:
        print("check_layers: found no module descriptors (algorithms/*/src/descriptor.cc)")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
