"""Runs a command; every second writes "<wall s> <program> <resident MB>" for each
swarmsim process under it to the file named first. Exits with the command's status."""
import os
import subprocess
import sys
import time


def descendants(pid):
    found, todo = [], [pid]
    while todo:
        p = todo.pop()
        found.append(p)
        try:
            for task in os.listdir(f"/proc/{p}/task"):
                with open(f"/proc/{p}/task/{task}/children") as f:
                    todo += [int(c) for c in f.read().split()]
        except OSError:
            pass
    return found


def sample(pid):
    try:
        program = open(f"/proc/{pid}/cmdline").read().split("\0")[0].rsplit("/", 1)[-1]
        for line in open(f"/proc/{pid}/status"):
            if line.startswith("VmRSS:"):
                return program, int(line.split()[1]) / 1024
    except OSError:
        pass
    return None, 0


out = open(sys.argv[1], "w")
child = subprocess.Popen(sys.argv[2:])
t0 = time.time()
while child.poll() is None:
    for pid in descendants(child.pid):
        program, mb = sample(pid)
        if program and program.startswith("swarmsim"):
            out.write(f"{time.time() - t0:.1f} {program} {mb:.1f}\n")
    out.flush()
    time.sleep(1)
sys.exit(child.returncode)
