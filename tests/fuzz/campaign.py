#!/usr/bin/env python3
"""Mutation campaign over the shipped programs' input formats (docs/development.md, "Fuzzing").

For each format, the repository's own files of that format are the seeds; a seeded,
structure-aware mutator makes N mutants of them, and each mutant goes through the real
front door a user would use:

  scenario   swarmsim validate MUTANT.yaml (in a copy of the seed's folder)
  geojson    swarmsim validate on a scenario whose world.buildings is the mutant
  esri_ascii swarmsim validate on a scenario whose world.dem is the mutant
  qgc_wpl    swarmsim validate on a scenario whose muscop mission_file is the mutant
  traffic    swarmsim-netsim standalone MUTANT.yaml positions.csv
  positions  swarmsim-netsim standalone traffic.yaml MUTANT.csv
  osm        swarmsim-osm-to-geojson MUTANT.osm OUT.geojson

Each result is one of: crash (signal, exit >= 128, sanitizer report, "terminate called",
Python traceback), hang (more than --timeout CPU seconds, or ten times that wall-clock), accepted (exit 0), clear (rejected with a line
`FILE:LINE: KEY: PROBLEM` or `FILE: KEY: PROBLEM` naming the mutant), unclear (rejected
otherwise). Every crash, hang and unclear input is kept under --out/<format>/ with the
program's output next to it; the table is printed and written to --out/table.md.

  python3 tests/fuzz/campaign.py --build build --out /tmp/campaign --seed 1 [--count 2000]
      [--jobs 2] [--timeout 20] [--formats scenario,osm]

Python 3 standard library only.
"""

import argparse
import concurrent.futures
import json
import os
import random
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

FORMATS = ["osm", "positions", "traffic", "qgc_wpl", "esri_ascii", "geojson", "scenario"]
CLASSES = ["crash", "hang", "accepted", "clear", "unclear"]

SPECIAL_NUMBERS = [
    "NaN", "nan", ".nan", "inf", "-inf", ".inf", "-.inf", "Infinity", "1e308", "-1e308", "1e309",
    "-1", "0", "-0", "9223372036854775808", "-9223372036854775809", "18446744073709551616",
    "1e-320", "4.9e-324", "2147483648", "-2147483649", "4294967296",
    "99999999999999999999999999999999999999", "0x7fffffff", "1_000", "", "abc", "\"1\"",
    "true", "null", "~", "1e", "--1", "+5", "0.0000001", "65536", "1e6", "1e9", "-1e9",
]
NUMBER_RE = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
WORD_RE = re.compile(rb"[A-Za-z_][A-Za-z0-9_:]*")


def git_files(pattern):
    out = subprocess.run(["git", "-C", str(REPO), "ls-files", pattern], check=True,
                         capture_output=True, text=True).stdout
    return [REPO / line for line in out.splitlines() if line]


# ----- mutators ---------------------------------------------------------------------------


def m_byte_flip(rng, data):
    if not data:
        return bytes([rng.randrange(256)])
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        i = rng.randrange(len(b))
        b[i] ^= 1 << rng.randrange(8)
    return bytes(b)


def m_insert(rng, data):
    i = rng.randint(0, len(data))
    junk = rng.choice([b"\x00", b"\xff\xfe", b"\xc3\x28", b"\xed\xa0\x80", b"\n", b"\t", b":",
                       b"{", b"[", b"]", b"}", b",", b"\"", b"'", b"<", b">", b"&", b"- ",
                       b"&a ", b"*a", b"!!binary ", b"%YAML 1.2\n", b"---\n", b"#",
                       bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))])
    return data[:i] + junk + data[i:]


def m_delete(rng, data):
    if not data:
        return data
    i = rng.randrange(len(data))
    return data[:i] + data[i + rng.randint(1, 32):]


def m_truncate(rng, data):
    return data[:rng.randint(0, len(data))]


def m_number(rng, data):
    spans = [m.span() for m in NUMBER_RE.finditer(data)]
    if not spans:
        return m_insert(rng, data)
    for _ in range(rng.randint(1, 3)):
        a, b = rng.choice(spans)
        if b > len(data):
            continue
        data = data[:a] + rng.choice(SPECIAL_NUMBERS).encode() + data[b:]
        spans = [m.span() for m in NUMBER_RE.finditer(data)] or [(0, 0)]
    return data


def m_word(rng, data):
    """Renames, swaps or deletes a word (a key, a header word, a tag name)."""
    spans = [m.span() for m in WORD_RE.finditer(data)]
    if not spans:
        return m_insert(rng, data)
    a, b = rng.choice(spans)
    word = data[a:b]
    choice = rng.randrange(4)
    if choice == 0:
        new = word + b"x"
    elif choice == 1:
        new = b""
    elif choice == 2:
        c, d = rng.choice(spans)
        new = data[c:d]
    else:
        new = word.upper() if word.islower() else word.lower()
    return data[:a] + new + data[b:]


def m_lines(rng, data):
    """Deletes, duplicates, swaps or repeats whole lines."""
    lines = data.split(b"\n")
    if len(lines) < 2:
        return m_insert(rng, data)
    i = rng.randrange(len(lines))
    j = rng.randrange(len(lines))
    choice = rng.randrange(4)
    if choice == 0:
        del lines[i]
    elif choice == 1:
        lines.insert(j, lines[i])
    elif choice == 2:
        lines[i], lines[j] = lines[j], lines[i]
    else:
        lines[i:i + 1] = [lines[i]] * rng.choice([50, 1000, 20000])
    return b"\n".join(lines)


def m_repeat(rng, data):
    """Huge repetition of a slice."""
    if not data:
        return data
    a = rng.randrange(len(data))
    b = min(len(data), a + rng.randint(1, 64))
    return data[:a] + data[a:b] * rng.choice([100, 5000, 100000]) + data[b:]


def m_encoding(rng, data):
    """NUL and invalid UTF-8 bytes, a BOM, CR line ends."""
    choice = rng.randrange(4)
    if choice == 0:
        return b"\xef\xbb\xbf" + data
    if choice == 1:
        return data.replace(b"\n", b"\r\n")
    i = rng.randint(0, len(data))
    return data[:i] + rng.choice([b"\x00", b"\x80\x81", b"\xf8\x88\x80\x80\x80", b"\xc0\xaf"]) + data[i:]


GENERIC = [m_byte_flip, m_insert, m_delete, m_truncate, m_number, m_number, m_word, m_lines,
           m_repeat, m_encoding]


def yaml_tree_edit(rng, data):
    """Key deletion/duplication/renaming and type swaps on `key: value` lines of YAML."""
    lines = data.split(b"\n")
    keyed = [i for i, l in enumerate(lines) if re.match(rb"^\s*-?\s*[A-Za-z_][\w]*\s*:", l)]
    if not keyed:
        return m_lines(rng, data)
    i = rng.choice(keyed)
    line = lines[i]
    m = re.match(rb"^(\s*-?\s*)([A-Za-z_]\w*)(\s*:\s*)(.*)$", line)
    indent, key, sep, value = m.groups()
    choice = rng.randrange(7)
    if choice == 0:
        del lines[i]
    elif choice == 1:
        lines.insert(i, line)  # duplicated key
    elif choice == 2:
        lines[i] = indent + key + b"_x" + sep + value
    elif choice == 3:  # scalar -> list / map / nothing
        lines[i] = indent + key + sep + rng.choice([b"[]", b"{}", b"[1, 2]", b"{a: 1}", b"",
                                                    b"[[[[[[[[1]]]]]]]]", b"!!str 1",
                                                    b"*undefined", b"&a 1", b"{" * 200])
    elif choice == 4:  # deep nesting
        depth = rng.choice([50, 200, 2000])
        lines[i] = indent + key + sep + b"[" * depth + b"1" + b"]" * depth
    elif choice == 5:  # a long list
        lines[i] = indent + key + sep + b"[" + b", ".join([value or b"1"] * rng.choice([100, 10000])) + b"]"
    else:  # huge string
        lines[i] = indent + key + sep + b"x" * rng.choice([1000, 100000])
    return b"\n".join(lines)


def json_tree_edit(rng, data, geometry=False):
    try:
        doc = json.loads(data)
    except ValueError:
        return m_byte_flip(rng, data)
    nodes = []

    def walk(node, parent, key):
        nodes.append((node, parent, key))
        if isinstance(node, dict):
            for k in list(node):
                walk(node[k], node, k)
        elif isinstance(node, list):
            for k in range(len(node)):
                walk(node[k], node, k)

    walk(doc, None, None)
    node, parent, key = rng.choice(nodes)
    if geometry and rng.random() < 0.4:
        geoms = [n for n, _, _ in nodes if isinstance(n, dict) and "type" in n and "coordinates" in n]
        if geoms:
            g = rng.choice(geoms)
            choice = rng.randrange(4)
            if choice == 0:
                g["type"] = rng.choice(["Point", "LineString", "MultiPolygon", "Polygon",
                                        "GeometryCollection", "MultiLineString", "Feature", 7, None])
            elif choice == 1:
                g["coordinates"] = rng.choice([[], [[]], [[[]]], [[[1]]], [[[1, 2, 3, 4, 5]]],
                                               [[[0, 0], [1, 0], [0, 0]]], 5, "x", {},
                                               [[[[0, 0], [1, 0], [1, 1], [0, 0]]]]])
            elif choice == 2:
                g["coordinates"] = [g["coordinates"]]
            else:
                g.pop(rng.choice(["type", "coordinates"]))
            return json.dumps(doc).encode()
    replacement = rng.choice([
        None, True, 0, -1, 1e308, 2 ** 63, 2 ** 64, -(2 ** 63) - 1, 10 ** 30, 1e-320, "NaN", "x",
        [], {}, [node], {"a": node}, "\u0000", "\u00ff"])
    if parent is None:
        doc = replacement
    elif rng.random() < 0.3 and isinstance(parent, dict):
        choice = rng.randrange(3)
        if choice == 0:
            parent.pop(key)
        elif choice == 1:
            parent[key + "_x"] = parent.pop(key)
        else:
            parent["properties" if key != "properties" else "type"] = node
    elif rng.random() < 0.2 and isinstance(parent, list):
        parent.extend([node] * rng.choice([2, 100, 5000]))
    else:
        parent[key] = replacement
    text = json.dumps(doc, allow_nan=True).encode()
    if rng.random() < 0.2:  # JSON text the Python encoder never writes
        text = NUMBER_RE.sub(lambda m: rng.choice([b"NaN", b"1e999", b"-1e999", b"1" * 400,
                                                   m.group(0)]), text, count=1)
    return text


def esri_edit(rng, data):
    words = [b"ncols", b"nrows", b"xllcorner", b"yllcorner", b"xllcenter", b"yllcenter",
             b"cellsize", b"NODATA_value", b"dx", b"dy", b"nodata_value", b"NCOLS"]
    lines = data.split(b"\n")
    header = [i for i, l in enumerate(lines) if re.match(rb"^[A-Za-z_]", l)]
    choice = rng.randrange(6)
    if choice == 0 and header:  # rename a header word
        i = rng.choice(header)
        parts = lines[i].split(None, 1)
        lines[i] = rng.choice(words) + b" " + (parts[1] if len(parts) > 1 else b"")
    elif choice == 1 and header:  # a header value
        i = rng.choice(header)
        parts = lines[i].split(None, 1)
        lines[i] = parts[0] + b" " + rng.choice(SPECIAL_NUMBERS + ["100000", "3037000500"]).encode()
    elif choice == 2:  # a header line added
        lines.insert(rng.randint(0, len(header)), rng.choice(words) + b" " +
                     rng.choice(SPECIAL_NUMBERS).encode())
    elif choice == 3:  # one value more or less in a row
        i = rng.randrange(len(lines))
        lines[i] = lines[i] + b" 7" if rng.random() < 0.5 else b" ".join(lines[i].split()[:-1])
    elif choice == 4 and header:  # header deleted
        del lines[rng.choice(header)]
    else:  # a data row repeated
        i = rng.randrange(len(lines))
        lines[i:i + 1] = [lines[i]] * rng.choice([2, 1000])
    return b"\n".join(lines)


def qgc_edit(rng, data):
    lines = data.split(b"\n")
    if len(lines) < 2:
        return m_insert(rng, data)
    i = rng.randrange(1, len(lines))
    cells = lines[i].split(b"\t")
    choice = rng.randrange(6)
    if choice == 0:  # column count
        lines[i] = b"\t".join(cells[:rng.randrange(len(cells) + 1)])
    elif choice == 1:
        lines[i] = b"\t".join(cells + [b"0"] * rng.randint(1, 3))
    elif choice == 2 and cells:  # a cell
        cells[rng.randrange(len(cells))] = rng.choice(SPECIAL_NUMBERS + ["21", "20", "22", "16", "17"]).encode()
        lines[i] = b"\t".join(cells)
    elif choice == 3:  # header
        lines[0] = rng.choice([b"QGC WPL 120", b"QGC WPL", b"", b"QGC WPL 110 extra", b"qgc wpl 110"])
    elif choice == 4:  # separators
        lines[i] = lines[i].replace(b"\t", rng.choice([b" ", b",", b"\t\t", b""]))
    else:  # many items
        lines[i:i + 1] = [lines[i]] * rng.choice([2, 1000, 50000])
    return b"\n".join(lines)


def osm_edit(rng, data):
    # Bounded repetitions: a scan stays linear in a mutant without the closing quote.
    attrs = list(re.finditer(rb'\b(\w{1,40}(?::\w{1,40})?)="([^"\n]{0,200})"', data))
    choice = rng.randrange(6)
    if choice < 2 and attrs:  # an attribute value
        m = rng.choice(attrs)
        new = rng.choice(SPECIAL_NUMBERS + ["building", "yes", "-90.1", "180.5", "10 m", "3;4",
                                            "<", "&amp;", "&bogus;", ""]).encode()
        return data[:m.start(2)] + new + data[m.end(2):]
    if choice == 2 and attrs:  # an attribute renamed or deleted
        m = rng.choice(attrs)
        return data[:m.start()] + rng.choice([b"", m.group(1) + b'x="1"', b'ref="-1"',
                                              m.group(0) + b" " + m.group(0)]) + data[m.end():]
    elements = list(re.finditer(rb"<(node|way|nd|tag|member|relation)\b[^>\n]{0,500}>", data))
    if choice == 3 and elements:  # an element deleted or duplicated
        m = rng.choice(elements)
        rep = b"" if rng.random() < 0.5 else m.group(0) * rng.choice([2, 1000])
        return data[:m.start()] + rep + data[m.end():]
    if choice == 4 and elements:  # a tag added
        m = rng.choice(elements)
        tag = rng.choice([b'<tag k="building" v="yes"/>', b'<tag k="height" v="1e308"/>',
                          b'<tag k="height" v="-5"/>', b'<tag k="building:levels" v="nan"/>',
                          b'<tag k="type" v="multipolygon"/>', b'<nd ref="999999"/>',
                          b'<member type="way" ref="1" role="outer"/>'])
        return data[:m.end()] + tag + data[m.end():]
    # unbalanced or deeply nested elements
    i = rng.randint(0, len(data))
    return data[:i] + rng.choice([b"<way>", b"</osm>", b"<a>" * 5000, b"<!DOCTYPE x [<!ENTITY a 'aaaa'>]>",
                                  b"<![CDATA[x]]>", b"<?xml?>"]) + data[i:]


SPECIFIC = {
    "scenario": [yaml_tree_edit] * 4,
    "traffic": [yaml_tree_edit] * 4,
    "positions": [lambda r, d: d.replace(b",", r.choice([b";", b" ", b",,", b"\t"]), r.randint(1, 3)),
                  m_lines, m_number, m_number],
    "geojson": [lambda r, d: json_tree_edit(r, d, geometry=True)] * 5,
    "esri_ascii": [esri_edit] * 4,
    "qgc_wpl": [qgc_edit] * 4,
    "osm": [osm_edit] * 4,
}

MAX_BYTES = 2 << 20  # a mutant is cut at 2 MiB


def mutate(rng, fmt, data):
    ops = GENERIC + SPECIFIC[fmt]
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3])):
        data = rng.choice(ops)(rng, data)
        if len(data) > MAX_BYTES:
            data = data[:MAX_BYTES]
    return data


# ----- targets ----------------------------------------------------------------------------


class Workspace:
    """A worker's folder: copies (symlinks) of the seed folders, the mutant written in place."""

    def __init__(self, root, build):
        self.root = root
        self.build = build
        root.mkdir(parents=True, exist_ok=True)
        for top in ["scenarios", "tests/scenarios", "netsim/test/data", "world/test/data"]:
            dst = root / top
            if not dst.exists():
                dst.parent.mkdir(parents=True, exist_ok=True)
                subprocess.run(["cp", "-rs", str(REPO / top), str(dst)], check=True)
        dem = root / "dem"
        dem.mkdir(exist_ok=True)
        scenario = (REPO / "scenarios/terrain/mountain_flat.yaml").read_text()
        (dem / "dem.yaml").write_text(scenario.replace("dems/mountain.asc", "dem.asc"))

    def place(self, rel, data):
        """Writes `data` at the workspace's `rel` (replacing the symlink); returns its path."""
        path = self.root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.is_symlink() or path.exists():
            path.unlink()
        path.write_bytes(data)
        return path

    def restore(self, rel):
        """Puts back the repository file at `rel` (a symlink), if there is one."""
        path = self.root / rel
        path.unlink()
        if (REPO / rel).exists():
            path.symlink_to(REPO / rel)


def command(fmt, ws, seed_rel, mutant):
    bin_dir = ws.build / "bin"
    if fmt in ("scenario", "geojson", "qgc_wpl", "esri_ascii"):
        driver = {
            "scenario": mutant,
            "geojson": ws.root / "scenarios/comms_stress/canyon_jammer.yaml",
            "qgc_wpl": ws.root / "scenarios/muscop/qgc_control.yaml",
            "esri_ascii": ws.root / "dem/dem.yaml",
        }[fmt]
        return [str(bin_dir / "swarmsim"), "validate", str(driver)]
    if fmt == "traffic":
        return [str(bin_dir / "swarmsim-netsim"), "standalone", str(mutant),
                str(ws.root / "netsim/test/data/positions.csv")]
    if fmt == "positions":
        return [str(bin_dir / "swarmsim-netsim"), "standalone",
                str(ws.root / "netsim/test/data/traffic.yaml"), str(mutant)]
    if fmt == "osm":
        return [str(bin_dir / "swarmsim-osm-to-geojson"), str(mutant), str(ws.root / "out.geojson")]
    raise ValueError(fmt)


# Per format: the git ls-files patterns of its seeds, and where a mutant goes in the
# workspace (None: in the seed's own place).
SEEDS = {
    "scenario": (["scenarios/*.yaml", "tests/scenarios/*.yaml"], None),
    "traffic": (["netsim/test/data/*.yaml"], "netsim/test/data/traffic.yaml"),
    "positions": (["netsim/test/data/*.csv"], "netsim/test/data/positions.csv"),
    "geojson": (["*.geojson"], "scenarios/comms_stress/canyon_buildings.geojson"),
    "esri_ascii": (["*.asc"], "dem/dem.asc"),
    "qgc_wpl": (["*.waypoints"], "scenarios/muscop/thesis_mission.waypoints"),
    "osm": (["*.osm"], "world/test/data/mutant.osm"),
}


def placement(fmt, seed):
    """Where a mutant of `seed` goes in the workspace (relative path)."""
    return SEEDS[fmt][1] or str(seed.relative_to(REPO))


def seeds_of(fmt):
    return [p for pattern in SEEDS[fmt][0] for p in git_files(pattern)]


SANITIZER_RE = re.compile(r"AddressSanitizer|UndefinedBehaviorSanitizer|runtime error:|"
                          r"LeakSanitizer|terminate called|Traceback \(most recent call last\)|"
                          r"Assertion .* failed|Segmentation fault|Aborted")


def clear_line(text, name):
    """The first line of `text` that names the file `name` clearly, or None: either
    `NAME[:LINE[:COLUMN]]: KEY: PROBLEM`, or another file's `FILE:LINE: KEY: PROBLEM`
    whose problem names `name` without citing a place in it (a reference into the mutant
    that does not hold)."""
    own = re.compile(r"(?:^|[\s/'\"(])" + re.escape(name) +
                     r"(?::\d+(?::\d+)?)?: ([^:\s][^:]*?): (\S.*)$")
    other = re.compile(r"(?:^|\s)[^\s:]+:\d+: ([^:\s][^:]*?): (\S.*)$")
    lines = text.splitlines()
    for line in lines[:1000] + lines[1000:][-1000:]:  # the first and the last lines
        line = line[:4000]  # the patterns stay cheap on a huge output
        if own.search(line):
            return line
        m = other.search(line)
        mention = r"(?:^|[\s/'\"(])" + re.escape(name)
        if m and re.search(mention + r"\b", m.group(2)) and not re.search(mention + ":", line):
            return line
    return None


def classify(rc, out, err, name):
    text = out + "\n" + err
    if rc is None:
        return "hang"
    if rc < 0 or rc >= 128 or SANITIZER_RE.search(text):
        return "crash"
    if rc == 0:
        return "accepted"
    return "clear" if clear_line(err, name) else "unclear"


def run_one(fmt, ws, seed, data, timeout):
    rel = placement(fmt, seed)
    mutant = ws.place(rel, data)
    cmd = command(fmt, ws, seed, mutant)
    # The limit is CPU time (the machine may be shared and loaded): SIGXCPU past it
    # (prlimit), with a wall-clock backstop of ten times as long.
    cpu = f"--cpu={int(timeout)}:{int(timeout) + 1}"
    try:
        p = subprocess.run(["prlimit", cpu, "nice", "-n", "10"] + cmd, capture_output=True,
                           timeout=10 * timeout, cwd=ws.root)
        rc, out, err = p.returncode, p.stdout, p.stderr
        if rc in (-signal.SIGXCPU, 128 + signal.SIGXCPU):
            rc = None
    except subprocess.TimeoutExpired as e:
        rc, out, err = None, e.stdout or b"", e.stderr or b""
    finally:
        ws.restore(rel)
    out = out.decode("utf-8", "replace")
    err = err.decode("utf-8", "replace")
    return classify(rc, out, err, mutant.name), rc, out, err, cmd


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(REPO / "build"), help="build folder (with bin/)")
    ap.add_argument("--out", required=True, help="results folder")
    ap.add_argument("--seed", type=int, default=1, help="random seed of the mutator")
    ap.add_argument("--count", type=int, default=2000, help="mutants per format")
    ap.add_argument("--jobs", type=int, default=2, help="programs run at once")
    ap.add_argument("--timeout", type=float, default=20,
                    help="CPU seconds before a run is a hang (wall clock: ten times as long)")
    ap.add_argument("--formats", default=",".join(FORMATS), help="comma-separated subset")
    args = ap.parse_args()

    out = Path(args.out).resolve()
    build = Path(args.build).resolve()
    formats = [f for f in args.formats.split(",") if f]
    for f in formats:
        if f not in FORMATS:
            sys.exit(f"campaign.py: --formats: unknown format '{f}', allowed: {', '.join(FORMATS)}")
    workers = [Workspace(out / "work" / f"w{i}", build) for i in range(args.jobs)]
    free = list(workers)
    lock = threading.Lock()
    table = {}
    t_start = time.monotonic()
    for fmt in formats:
        seeds = seeds_of(fmt)
        if not seeds:
            sys.exit(f"campaign.py: {fmt}: no seed file in the repository")
        jobs = range(args.count)
        counts = {c: 0 for c in CLASSES}
        kept = out / fmt
        t0 = time.monotonic()

        def task(i):
            rng = random.Random(f"{args.seed}:{fmt}:{i}")  # mutant i alone reproduces
            seed = seeds[rng.randrange(len(seeds))]
            data = mutate(rng, fmt, seed.read_bytes())
            with lock:
                ws = free.pop()
            try:
                result = run_one(fmt, ws, seed, data, args.timeout)
            finally:
                with lock:
                    free.append(ws)
            return i, seed, data, result

        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            for i, seed, data, (cls, rc, so, se, cmd) in pool.map(task, jobs):
                counts[cls] += 1
                if (i + 1) % 250 == 0 and i + 1 < args.count:
                    print(f"{fmt}: {i + 1} done: " + ", ".join(f"{c} {counts[c]}" for c in CLASSES),
                          flush=True)
                if cls in ("crash", "hang", "unclear"):
                    kept.mkdir(parents=True, exist_ok=True)
                    name = f"{cls}-{i:05d}"
                    suffix = Path(placement(fmt, seed)).suffix
                    (kept / (name + suffix)).write_bytes(data)
                    (kept / (name + ".txt")).write_text(
                        f"seed file: {seed.relative_to(REPO)}\ncommand: {' '.join(cmd)}\n"
                        f"exit: {rc}\n--- stdout\n{so[-4000:]}\n--- stderr\n{se[-4000:]}\n")
        table[fmt] = (counts, time.monotonic() - t0, len(seeds))
        print(f"{fmt}: " + ", ".join(f"{c} {counts[c]}" for c in CLASSES) +
              f" ({table[fmt][1]:.0f} s)", flush=True)
    wall = time.monotonic() - t_start
    lines = [f"seed {args.seed}, {args.count} mutants per format, jobs {args.jobs}, "
             f"timeout {args.timeout:g} s, wall {wall:.0f} s", "",
             "| format | seeds | " + " | ".join(CLASSES) + " | wall |",
             "|---|---|" + "---|" * len(CLASSES) + "---|"]
    for fmt, (counts, secs, nseeds) in table.items():
        lines.append(f"| {fmt} | {nseeds} | " + " | ".join(str(counts[c]) for c in CLASSES) +
                     f" | {secs:.0f} s |")
    text = "\n".join(lines) + "\n"
    print(text)
    (out / "table.md").write_text(text)
    bad = sum(counts[c] for counts, _, _ in table.values() for c in ("crash", "hang", "unclear"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
