"""Runs a command and writes "<wall s> <program> <resident MB> <peak MB>" (VmRSS, VmHWM)
for each swarmsim process under it, four times a second, to the file named first. Exits
with the command's status. Usage: python3 bench/sample_rss.py FILE COMMAND..."""
import os
import subprocess
import sys
import time


def descendants(pid):
    found, pending = [], [pid]
    while pending:
        p = pending.pop()
        found.append(p)
        try:
            for task in os.listdir(f"/proc/{p}/task"):
                with open(f"/proc/{p}/task/{task}/children") as f:
                    pending += [int(c) for c in f.read().split()]
        except OSError:
            pass
    return found


def sample(pid):
    try:
        program = open(f"/proc/{pid}/cmdline").read().split("\0")[0].rsplit("/", 1)[-1]
        kb = {}
        for line in open(f"/proc/{pid}/status"):
            key, _, value = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                kb[key] = int(value.split()[0])
        return program, kb["VmRSS"] / 1024, kb["VmHWM"] / 1024
    except (OSError, KeyError):
        return None, 0, 0


out = open(sys.argv[1], "w")
child = subprocess.Popen(sys.argv[2:])
t0 = time.time()
while child.poll() is None:
    for pid in descendants(child.pid):
        program, mb, peak_mb = sample(pid)
        if program and program.startswith("swarmsim"):
            out.write(f"{time.time() - t0:.1f} {program} {mb:.1f} {peak_mb:.1f}\n")
    out.flush()
    time.sleep(0.25)
sys.exit(child.returncode)
