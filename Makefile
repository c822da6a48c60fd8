# ICPGolog: the two commands are `make demo` and `make test`.
BUILD_DIR   ?= build
BUILD_TYPE  ?= Release
ASAN_DIR    ?= build-asan
JOBS        ?= 2
MAKEFLAGS   += --no-print-directory
CMAKE_FLAGS ?=

.PHONY: all deps build debug asan test test-prolog test-cpp test-asan demo bench experiments clean shm-clean

all: build

deps:
	@bash scripts/deps.sh

$(BUILD_DIR)/CMakeCache.txt: CMakeLists.txt | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS) >/dev/null

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Debug build with ASan+UBSan; `make test-asan` runs the whole suite against it.
debug asan: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=Debug -DICP_SANITIZE=ON >/dev/null
	cmake --build $(ASAN_DIR) -j $(JOBS)

test: build
	@bash tests/run_all.sh $(BUILD_DIR)

test-asan: asan
	@bash tests/run_all.sh $(ASAN_DIR)

test-prolog: build
	@bash tests/run_all.sh $(BUILD_DIR) prolog

test-cpp: build
	@bash tests/run_all.sh $(BUILD_DIR) cpp

demo: build
	@bash scripts/demo.sh $(BUILD_DIR)

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

# Seeded end-to-end runs (about an hour); tables under docs/bench/.
experiments: build
	@bash scripts/experiments.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR) out

# Lists the project's shared-memory segments and removes the stale ones
# (those no process maps, e.g. a killed body's); see docs/AGENT.md.
shm-clean:
	@bash scripts/shm_clean --remove
