#!/bin/sh
# Test makefile_local_overrides: lines copied from Makefile.inc into Makefile.local
# and edited there override the defaults; the command line overrides both.
# usage: check_makefile_local.sh <source dir> <scratch dir>
set -eu
# A `make test JOBS=2` that runs this passes JOBS=2 down (MAKEFLAGS, and make exports a
# command-line variable to the environment): the makes below must see neither.
unset MAKEFLAGS MFLAGS MAKELEVEL CXX CC BUILD_TYPE CXXFLAGS_EXTRA BUILD_DIR JOBS PREFIX DECK OUT_DIR
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
cp "$src/Makefile" "$src/Makefile.inc" "$work/"
cd "$work"
fail() { echo "makefile_local_overrides: $*"; exit 1; }
# Defaults without Makefile.local.
out=$(make -s print-config)
echo "$out" | grep -qx "BUILD_TYPE=Release" || fail "default BUILD_TYPE is not Release: $out"
echo "$out" | grep -qx "CXX=g++" || fail "default CXX is not g++: $out"
# Copied lines, edited (they keep their ?=).
grep '^BUILD_TYPE' Makefile.inc | sed 's/Release/Debug/' > Makefile.local
grep '^CXX *?=' Makefile.inc | sed 's/g++/clang++/' >> Makefile.local
grep '^JOBS' Makefile.inc | sed 's/?=.*/?= 7/' >> Makefile.local
grep '^DECK' Makefile.inc | sed 's|decks/baseline.deck|decks/other.deck|' >> Makefile.local
out=$(make -s print-config)
echo "$out" | grep -qx "BUILD_TYPE=Debug" || fail "Makefile.local BUILD_TYPE not applied: $out"
echo "$out" | grep -qx "CXX=clang++" || fail "Makefile.local CXX not applied: $out"
echo "$out" | grep -qx "JOBS=7" || fail "Makefile.local JOBS not applied: $out"
echo "$out" | grep -qx "DECK=decks/other.deck" || fail "Makefile.local DECK not applied: $out"
echo "$out" | grep -qx "PREFIX=/usr/local" || fail "an untouched line changed: $out"
# A plain assignment in Makefile.local works too, and the command line wins over it.
echo "PREFIX = /opt/imra" >> Makefile.local
out=$(make -s print-config BUILD_TYPE=RelWithDebInfo)
echo "$out" | grep -qx "PREFIX=/opt/imra" || fail "Makefile.local PREFIX not applied: $out"
echo "$out" | grep -qx "BUILD_TYPE=RelWithDebInfo" || fail "the command line does not win: $out"
echo "makefile_local_overrides: ok"
