# glassbench — the two set-up commands (make demo, make test) and the developer targets.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
OUT ?= out
GLASSBENCH = $(BUILD_DIR)/apps/glassbench

.PHONY: all deps configure build demo test bench clean test-asan fuzz package

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) > $(BUILD_DIR).configure.log 2>&1 || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@scripts/demo.sh $(GLASSBENCH) $(OUT)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	@scripts/bench.sh $(BUILD_DIR) $(OUT)

# The Debian packages of the build (docs/library.md, "Debian package") into $(BUILD_DIR)/, then the
# test that unpacks and runs them.
package: build
	@cd $(BUILD_DIR) && cpack -G DEB > ../$(BUILD_DIR).package.log 2>&1 || (cat ../$(BUILD_DIR).package.log; exit 1)
	@tests/package/deb_test.sh $(BUILD_DIR) $(BUILD_DIR)

# Rewrites the error-bound suite's bounds from fresh renders and shows the diff (docs/testing.md).
.PHONY: bounds
bounds: build
	@scripts/regenerate-bounds.sh $(BUILD_DIR)

# The whole suite under AddressSanitizer + UBSan in its own build tree (docs/testing.md).
# -O1 -g1: line tables are all a sanitizer report needs; compiles about twice as fast as -O2 -g.
# intercept_tls_get_addr=0: GCC 12's runtime misreads some dynamic TLS blocks (those of a dlopen'ed
# library, such as the OIIO module) as old-glibc headers and LeakSanitizer's tracer then crashes at
# exit ("Tracer caught signal 11"); without the interceptor it scans static TLS and threads as before.
ASAN_DIR ?= build-asan
test-asan: deps
	@cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DGLASSBENCH_SANITIZE=ON -DGLASSBENCH_BUILD_BENCH=OFF > $(ASAN_DIR).configure.log 2>&1 || (cat $(ASAN_DIR).configure.log; exit 1)
	@cmake --build $(ASAN_DIR) -j $(JOBS)
	@cd $(ASAN_DIR) && ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

# libFuzzer targets built with clang in their own tree, each run FUZZ_SECONDS (docs/testing.md).
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 20
fuzz: deps
	@CC=clang CXX=clang++ cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLASSBENCH_FUZZ=ON -DGLASSBENCH_BUILD_TESTS=OFF -DGLASSBENCH_BUILD_BENCH=OFF > $(FUZZ_DIR).configure.log 2>&1 || (cat $(FUZZ_DIR).configure.log; exit 1)
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_targets
	@scripts/fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log $(BUILD_DIR).package.log $(OUT) $(ASAN_DIR) $(ASAN_DIR).configure.log $(FUZZ_DIR) $(FUZZ_DIR).configure.log
