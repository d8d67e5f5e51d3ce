#!/usr/bin/env python3
"""Docs and comments describe the current system: fails on words about how the project
was developed (issue numbers, sessions, engineers, before/after narratives) and on
references to files outside the repository.

Checked: every Markdown file (README.md, docs/, component READMEs) and the comments of
the source, build and scenario files (C++ // and /* */, # in Python, CMake, shell and
YAML, Python docstrings).

Usage: check_docs.py [SOURCE_DIR]   (exit 1 and one `file:line: phrase` line per finding)
"""
import pathlib
import re
import subprocess
import sys

# Phrases that tell development history or point outside the repository.
FORBIDDEN = [
    (r"\bissues?\s*#?\d+", "an issue number"),
    (r"\b(?:this|that|the (?:first|second|third|last|next)|a later|an earlier) session\b",
     "development sessions"),
    (r"\bsessions? of work\b", "development sessions"),
    (r"\b(?:first|second|third|next) wave\b", "development waves"),
    (r"\b(?:other |five |two |the )?engineers?\b", "who worked on it"),
    (r"\bhelper (?:engineer|session)s?\b", "who worked on it"),
    (r"\.\./shared/|\bshared/(?:reference|docs)\b", "a path outside the repository"),
    (r"\bREFERENCE_FACTS\b|\bARCHITECTURE\.md\b|\bSTYLE\.md\b", "a file outside the repository"),
    (r"\bpreviously\b", "history"),
    (r"\bused to (?:be|do|take|run|give)\b", "history"),
    (r"\b(?:has|have) been (?:replaced|removed|renamed|moved|rewritten|fixed)\b", "history"),
    (r"\b(?:was|were) (?:replaced|removed|renamed|moved|rewritten|fixed) (?:by|with|in)\b",
     "history"),
    (r"\bwe (?:added|fixed|changed|removed|replaced|rewrote|moved)\b", "history"),
    (r"\b(?:before|after) (?:this|the) (?:change|fix|redesign|rewrite)\b", "history"),
]
PATTERN = re.compile("|".join(f"(?:{p})" for p, _ in FORBIDDEN), re.I)

HASH_COMMENTS = {".py", ".sh", ".cmake", ".yaml", ".yml", ".toml", ".cfg", ".txt"}
SLASH_COMMENTS = {".cc", ".h", ".hpp", ".cpp", ".c", ".lcm", ".js", ".ts"}


def tracked_files(root):
    out = subprocess.run(["git", "-C", str(root), "ls-files", "-co", "--exclude-standard"],
                         capture_output=True, text=True, check=True).stdout
    return [root / line for line in out.splitlines() if line]


def comment_lines(path, text):
    """(line number, text) of the parts of `text` that are prose: the whole file for
    Markdown, comments (and Python docstrings) for code."""
    suffix = path.suffix if path.name != "CMakeLists.txt" else ".cmake"
    if path.name == "Makefile":
        suffix = ".sh"
    lines = text.splitlines()
    if suffix == ".md":
        return list(enumerate(lines, 1))
    found = []
    if suffix in SLASH_COMMENTS:
        in_block = False
        for n, line in enumerate(lines, 1):
            if in_block:
                found.append((n, line))
                in_block = "*/" not in line
                continue
            code = re.sub(r'"(?:\\.|[^"\\])*"', '""', line)
            if "//" in code:
                found.append((n, code[code.index("//"):]))
            if "/*" in code:
                found.append((n, code[code.index("/*"):]))
                in_block = "*/" not in code[code.index("/*"):]
    elif suffix in HASH_COMMENTS:
        in_doc = False
        for n, line in enumerate(lines, 1):
            stripped = line.strip()
            if suffix == ".py" and (stripped.startswith('"""') or in_doc):
                found.append((n, line))
                quotes = stripped.count('"""')
                in_doc = (in_doc and quotes == 0) or (not in_doc and quotes == 1)
                continue
            code = re.sub(r'"(?:\\.|[^"\\])*"|\'(?:\\.|[^\'\\])*\'', '""', line)
            if "#" in code:
                found.append((n, code[code.index("#"):]))
    return found


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    problems = []
    for path in tracked_files(root):
        if not path.is_file() or path.suffix in {".png", ".csv", ".json", ".asc", ".osm"}:
            continue
        if path.relative_to(root).parts[0] in {"build", "build-debug", ".venv"}:
            continue
        if path.resolve() == pathlib.Path(__file__).resolve():
            continue  # this file lists the phrases
        try:
            text = path.read_text()
        except (UnicodeDecodeError, OSError):
            continue
        for n, line in comment_lines(path, text):
            m = PATTERN.search(line)
            if m:
                problems.append(f"{path.relative_to(root)}:{n}: '{m.group(0)}'")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
