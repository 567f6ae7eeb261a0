# SPDX-License-Identifier: GPL-3.0-or-later
"""File helpers shared by the integration tests (testUtilities, testReliability,
testBadInputCatalogue): edit a case's file in place, read a file whole."""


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
