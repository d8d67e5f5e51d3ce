"""Relative file paths of a scenario made absolute, so that a copy of the scenario written
somewhere else (a sweep's run folder, `swarmsim.run` of a dict) still finds its data.

The CLI reads a relative path against the folder of the file it was written in
(docs/scenario.md). Which keys hold paths comes from the scenario catalogue
(`swarmsim schema --json`: the fields of kind `path` in the scenario's sections and in
every module's parameters, e.g. `world.dem`, `world.buildings`, MUSCOP's
`mission_file`); a `module: python` script counts as a path when the CLI reads it as
one (it ends in `.py` or contains a `/`; otherwise it is a dotted module name).
"""
from __future__ import annotations

import functools
import json
import os
import subprocess
from pathlib import Path
from typing import Any, Dict, List

from swarmsim.runs import find_cli


@functools.lru_cache(maxsize=None)
def catalogue(cli: str) -> Dict[str, Any]:
    """`swarmsim schema --json` of the CLI `cli`: the scenario schema and the module descriptors."""
    proc = subprocess.run([cli, "schema", "--json"], capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{cli} schema --json exited with {proc.returncode}: {proc.stderr.strip()}")
    return json.loads(proc.stdout)


def _absolute(value: Any, base_dir: Path) -> Any:
    if isinstance(value, str) and value and not os.path.isabs(value):
        return os.path.normpath(os.path.join(os.path.abspath(base_dir), value))
    return value


def _walk(fields: List[Dict[str, Any]], node: Any, base_dir: Path) -> None:
    """Absolute paths for every `path` field of `fields` found in the map `node`, recursively."""
    if not isinstance(node, dict):
        return
    for field in fields:
        key = field["key"]
        if key not in node:
            continue
        if field.get("kind") == "path":
            node[key] = _absolute(node[key], base_dir)
        inner = (field.get("element") or {}).get("fields")
        if not inner:
            continue
        items = node[key] if field.get("kind") == "list" and isinstance(node[key], list) else [node[key]]
        for item in items:
            _walk(inner, item, base_dir)


def _is_script_path(script: Any) -> bool:
    return isinstance(script, str) and ("/" in script or script.endswith(".py"))


def absolute_paths(scenario: Dict[str, Any], base_dir: os.PathLike, cli: str = None) -> None:
    """Makes every relative file path of `scenario` (a scenario dict, changed in place)
    absolute, read against the folder `base_dir`; absolute paths stay as they are."""
    base_dir = Path(base_dir)
    cat = catalogue(cli or find_cli())
    _walk(cat["schema"]["fields"], scenario, base_dir)
    descriptors = {d["name"]: d for d in cat["modules"]}
    for module in scenario.get("modules") or []:
        if not isinstance(module, dict) or not isinstance(module.get("params"), dict):
            continue
        params = module["params"]
        descriptor = descriptors.get(module.get("module"))
        if descriptor is not None:
            _walk(descriptor["params"]["fields"], params, base_dir)
        if module.get("module") == "python" and _is_script_path(params.get("script")):
            params["script"] = _absolute(params["script"], base_dir)
