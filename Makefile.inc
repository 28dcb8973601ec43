# IMRA site configuration. To change a setting, copy its line to Makefile.local
# and edit it there: Makefile.local is read first, and every line here sets only
# what is still unset (?=). Read by the top-level Makefile, which drives CMake and CTest.

# Compilers
CXX        ?= g++
CC         ?= gcc

# Build type: Release, Debug or RelWithDebInfo
BUILD_TYPE ?= Release

# Extra compiler flags (appended to CMake's flags for BUILD_TYPE)
CXXFLAGS_EXTRA ?=

# Where the build goes (relative to the source tree, or absolute)
BUILD_DIR  ?= build

# Parallel jobs for building and testing
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)

# Install prefix for `make install`
PREFIX     ?= /usr/local

# The default deck of `make run`, and where its outputs go
DECK       ?= decks/baseline.deck
OUT_DIR    ?= out
