# Thin driver: configuration lives in Makefile.inc (and an optional Makefile.local).
# Makefile.local is read first, so any line copied into it from Makefile.inc and
# edited there wins (Makefile.inc sets only what is still unset); a variable on the
# make command line wins over both. `make print-config` shows the result
# (test makefile_local_overrides).
# make's built-in CXX and CC would count as set: drop them so that ?= can set them.
ifeq ($(origin CXX),default)
undefine CXX
endif
ifeq ($(origin CC),default)
undefine CC
endif
-include Makefile.local
include Makefile.inc

CMAKE_FLAGS = -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
              -DCMAKE_CXX_COMPILER=$(CXX) -DCMAKE_C_COMPILER=$(CC) \
              -DCMAKE_INSTALL_PREFIX=$(PREFIX) \
              -DCMAKE_CXX_FLAGS="$(CXXFLAGS_EXTRA)"

.PHONY: all setup configure build run test quick validate bench docs install clean print-config sanitize fuzz fuzz-smoke

all: build

setup:
	./tools/setup.sh

$(BUILD_DIR)/CMakeCache.txt:
	cmake $(CMAKE_FLAGS)

configure:
	cmake $(CMAKE_FLAGS)

build: $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Command 1 of the README: the main job on the default deck.
run: build
	$(BUILD_DIR)/bin/imra run $(DECK) -o $(OUT_DIR)

# Command 2 of the README: the whole suite through CTest.
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The quick subset (CTest label `quick`, under a minute).
quick: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L quick

validate: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L validation

bench: build
	cmake --build $(BUILD_DIR) -j $(JOBS) --target benchmarks

# Regenerate doc/deck-reference.md and the deck template from the card registry.
docs: build
	$(BUILD_DIR)/bin/imra cards --markdown > doc/deck-reference.md
	$(BUILD_DIR)/bin/imra cards --template > decks/template.deck

# ASan + UBSan build in its own folder, then the quick tests under it (doc/fuzzing.md).
# RelWithDebInfo at -O1 with line tables only (-g1): what ASan recommends, and the
# cheapest build that still gives file:line in every report. LeakSanitizer ignores the
# one leak inside libOSMesa itself.
SANITIZE_DIR    ?= build-asan
SANITIZE_LABELS ?= quick
# Extra CMake settings of the sanitizer build; CI passes -DIMRA_WITH_FIGURES=OFF (doc/fuzzing.md, "CI").
SANITIZE_CMAKE_ARGS ?=
SANITIZE_FLAGS   = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
sanitize:
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=$(CXX) \
	      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	      -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" \
	      -DCMAKE_SHARED_LINKER_FLAGS="$(SANITIZE_FLAGS)" $(SANITIZE_CMAKE_ARGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan-suppressions.txt \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -L '$(SANITIZE_LABELS)'

# The deck fuzzer (clang + libFuzzer; skipped when missing): a short fixed-seed run, or a long one.
fuzz-smoke:
	./tools/fuzz-deck.sh smoke

fuzz:
	./tools/fuzz-deck.sh run $(FUZZ_ARGS)

install: build
	cmake --install $(BUILD_DIR)

print-config:
	@echo "CXX=$(CXX)"
	@echo "CC=$(CC)"
	@echo "BUILD_TYPE=$(BUILD_TYPE)"
	@echo "CXXFLAGS_EXTRA=$(CXXFLAGS_EXTRA)"
	@echo "BUILD_DIR=$(BUILD_DIR)"
	@echo "JOBS=$(JOBS)"
	@echo "PREFIX=$(PREFIX)"
	@echo "DECK=$(DECK)"
	@echo "OUT_DIR=$(OUT_DIR)"

clean:
	rm -rf $(BUILD_DIR)
