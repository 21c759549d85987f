# cdprsim: `make demo` and `make test` work on a fresh Debian 12 machine (they install what is
# missing through scripts/install-deps.sh, which uses apt-get).
BUILD ?= build
JOBS ?= 2
FUZZ_SECONDS ?= 60
CMAKE_FLAGS ?=

.PHONY: all deps configure build test demo bench asan fuzz format format-check clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The main job on the built-in defaults: the paper's CPR-A..D comparison (sec. 2.3) in both moment
# maps and the CWU seed case, with their HTML reports and cdprsim-demo/index.html linking them.
demo: build
	./$(BUILD)/cdprsim demo --out cdprsim-demo

bench: deps
	cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DCDPR_BUILD_BENCHMARKS=ON
	cmake --build build-bench -j $(JOBS) --target cdpr_bench
	./build-bench/bench/cdpr_bench

# The suite under ASan + UBSan, built by clang 14 together with the libFuzzer harnesses: one
# sanitized tree serves both (clang compiles this code base 2-3x faster than g++ with the
# sanitizers on; docs/validation.md sec. 9). The fuzz coverage is on the loaders (cdpr_io) only
# here; tools/fuzz.sh's own tree (BUILD=build-fuzz) instruments everything.
ASAN_BUILD ?= build-asan
asan: deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug \
	  -DCDPR_SANITIZE=ON -DCDPR_BUILD_FUZZERS=ON -DCDPR_FUZZ_COVERAGE=io -DCMAKE_CXX_FLAGS_DEBUG="-O1"
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# libFuzzer on the YAML loaders, FUZZ_SECONDS per target (docs/validation.md); reuses the tree of
# `make asan` when there is one.
fuzz: deps
	BUILD=$(ASAN_BUILD) bash tools/fuzz.sh $(FUZZ_SECONDS)

format:
	clang-format-14 -i $$(git ls-files '*.cpp' '*.hpp')

format-check:
	bash tools/check-format.sh

clean:
	rm -rf build build-asan build-bench build-dbg build-fuzz cdprsim-demo
