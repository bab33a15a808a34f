# swarmtrack: the two commands of the README, plus bench and format.
#   make demo   install missing dependencies, build, run the paper's scenario, write results and plots
#   make test   install missing dependencies, build Release and ASan+UBSan, run every test in both
#   make fuzz   build the libFuzzer targets (clang, ASan+UBSan) and run each 10 min; fuzz-smoke: 60 s each
#   make tsan   ThreadSanitizer build of the threaded paths (sweep threads, the tree's OpenMP step), run once
JOBS    ?= $(shell nproc)
RELEASE := build/release
ASAN    := build/asan
FUZZ    := build/fuzz
PYTHON  := /usr/bin/python3
# ccache for the fuzz and TSan trees where it is installed (scripts/install-deps.sh)
CCACHE_LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
DEMO_OUT ?= results/demo

.PHONY: all deps build build-asan demo test bench bench-viewer format clean build-fuzz fuzz fuzz-smoke tsan

all: build

deps:
	@bash scripts/install-deps.sh

$(RELEASE)/CMakeCache.txt: | deps
	cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DSWARMTRACK_WERROR=ON

# The sanitizer tree is built with clang (installed for the fuzz and TSan trees): at -O0
# with ASan+UBSan it compiles a file in about 60 % of GCC's time (docs/model.md §14),
# and this tree is the largest part of `make test`. No viewer: its test is Release only.
$(ASAN)/CMakeCache.txt: | deps
	CC=clang CXX=clang++ cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Debug -DSWARMTRACK_WERROR=ON -DSWARMTRACK_SANITIZE=ON -DSWARMTRACK_BUILD_BENCH=OFF -DSWARMTRACK_BUILD_VIEWER=OFF

build: deps $(RELEASE)/CMakeCache.txt
	cmake --build $(RELEASE) -j $(JOBS)

build-asan: deps $(ASAN)/CMakeCache.txt
	cmake --build $(ASAN) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(RELEASE)/swarmtrack $(DEMO_OUT)

test: build build-asan
	@echo "== Release tests =="
	cd $(RELEASE) && ctest --output-on-failure -j $(JOBS)
	@echo "== AddressSanitizer + UndefinedBehaviorSanitizer tests =="
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS)

bench: build
	@bash scripts/bench.sh $(RELEASE)

# The browser viewer at 100, 10^4 and 10^5 UAVs: load time, size, fps (docs/viewer.md).
bench-viewer: build
	@bash bench/viewer_bench.sh $(RELEASE)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

$(FUZZ)/CMakeCache.txt: | deps
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ) -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O0" $(CCACHE_LAUNCHER) -DSWARMTRACK_FUZZ=ON -DSWARMTRACK_WERROR=OFF -DSWARMTRACK_BUILD_TESTS=OFF -DSWARMTRACK_BUILD_BENCH=OFF -DSWARMTRACK_WITH_MPI=OFF

build-fuzz: deps $(FUZZ)/CMakeCache.txt
	cmake --build $(FUZZ) -j $(JOBS) --target fuzz_scenario fuzz_cli

fuzz: build-fuzz
	@bash scripts/fuzz.sh $(FUZZ) 600

fuzz-smoke: build-fuzz
	@bash scripts/fuzz.sh $(FUZZ) 60

# ThreadSanitizer (docs/reliability.md): the sweep's worker threads and the
# interference tree's OpenMP step, clang + LLVM's libomp with Archer.
TSAN := build/tsan
$(TSAN)/CMakeCache.txt: | deps
	CC=clang CXX=clang++ cmake -S . -B $(TSAN) -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g" $(CCACHE_LAUNCHER) -DSWARMTRACK_TSAN=ON -DSWARMTRACK_WERROR=OFF -DSWARMTRACK_BUILD_TESTS=OFF -DSWARMTRACK_BUILD_BENCH=OFF -DSWARMTRACK_BUILD_PYTHON=OFF -DSWARMTRACK_BUILD_VIEWER=OFF -DSWARMTRACK_WITH_MPI=OFF

tsan: deps $(TSAN)/CMakeCache.txt
	cmake --build $(TSAN) -j $(JOBS) --target tsan_threads
	@bash scripts/tsan.sh $(TSAN)

clean:
	rm -rf build
