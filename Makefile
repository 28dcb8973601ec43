# Thin driver: configuration lives in Makefile.inc (and an optional Makefile.local).
include Makefile.inc
-include Makefile.local

CMAKE_FLAGS = -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
              -DCMAKE_CXX_COMPILER=$(CXX) -DCMAKE_C_COMPILER=$(CC) \
              -DCMAKE_INSTALL_PREFIX=$(PREFIX) \
              -DCMAKE_CXX_FLAGS="$(CXXFLAGS_EXTRA)"

.PHONY: all setup configure build run test validate bench docs install clean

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

validate: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L validation

bench: build
	cmake --build $(BUILD_DIR) -j $(JOBS) --target benchmarks

# Regenerate doc/deck-reference.md and the deck template from the card registry.
docs: build
	$(BUILD_DIR)/bin/imra cards --markdown > doc/deck-reference.md
	$(BUILD_DIR)/bin/imra cards --template > decks/template.deck

install: build
	cmake --install $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR)
