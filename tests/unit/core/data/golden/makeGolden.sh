#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates the expected output of the golden dictionary tests (tests/unit/core/GoldenTest.cpp).
# The .expected files were made ONCE with OpenFOAM v1912 (Debian bookworm package
# openfoam 1912.200626) by running, in this directory,
#
#     foamDictionary -expand NAME.dict > NAME.expected
#
# with WM_PROJECT_DIR=/usr/share/openfoam (the Debian binaries need it), WM_PROJECT_SITE=$PWD/site
# (so that #includeEtc finds site/etc/caseDicts/...), ERA_GOLDEN_DIR=$PWD and ERA_GOLDEN_WORD=hello
# (environment variables used by includes.dict and macros.dict; the test sets the same values).
# Do not regenerate them with our own reader: they are the reference.
set -eu
cd "$(dirname "$0")"
command -v foamDictionary >/dev/null || { echo "foamDictionary (OpenFOAM v1912) not found" >&2; exit 1; }
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export WM_PROJECT_SITE="$PWD/site"
export ERA_GOLDEN_DIR="$PWD"
export ERA_GOLDEN_WORD=hello
for f in *.dict; do
    foamDictionary -expand "$f" > "${f%.dict}.expected"
    echo "wrote ${f%.dict}.expected"
done
