# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers shared by the integration tests (testUtilities, testReliability,
testBadInputCatalogue): edit a case's file in place, read a file whole, stop a running solver
with a signal."""
import subprocess


def edit(path, old, new, count=-1):
    """Replace `old` by `new` in the file at `path` (text or bytes, so binary field files too):
    the first `count` occurrences, all with -1. `old` must occur."""
    with open(path, "rb") as f:
        data = f.read()
    old, new = (s.encode() if isinstance(s, str) else s for s in (old, new))
    assert old in data, f"{old!r} not in {path}"
    with open(path, "wb") as f:
        f.write(data.replace(old, new, count))


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def stop_by_signal(command, sig, timeout):
    """Run `command` (a solver), send it `sig` once it is in its time loop (its first "Time ="
    line on stdout: a signal sent earlier could come before its handler is installed, as a fixed
    sleep did in slow sanitized builds), and wait for its end: (return code, stdout, stderr)."""
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    read = []
    for line in proc.stdout:
        read.append(line)
        if line.startswith("Time ="):
            break
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, "".join(read) + out, err
