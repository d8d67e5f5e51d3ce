# The two commands of the quick start, and their parts.
#   make run    install dependencies, build, run scenarios/quickstart.yaml
#   make test   install dependencies, build, run every test (CTest, then pytest of
#               bindings/python in .venv, inside a private network namespace)
#   make test-sanitize  the same with the `debug` preset (AddressSanitizer and
#               UndefinedBehaviorSanitizer, build-debug/)
#   make fuzz   build the libFuzzer targets (preset `fuzz`, clang, build-fuzz/) and run
#               each for FUZZ_SECONDS (default 600) on its seed corpus; FUZZ_TARGETS
#               (names of tests/fuzz/*_fuzz.cc, space-separated) picks some
#   make baselines  re-record the stored protocol-timing baselines (tests/baselines/*.json,
#               `swarmsim check --record`) from fresh runs, on purpose, after a change
#               that moves them
# WERROR=ON|OFF  configure with SWARMSIM_WERROR (compiler warnings are errors; CI sets ON);
#               unset: keep what the build folder has
PRESET ?= release
OUT ?= runs/quickstart
FUZZ_SECONDS ?= 600
FUZZ_TARGETS ?=
BUILD_DIR = $(if $(filter debug,$(PRESET)),build-debug,build)
# pytest of the `debug` preset: swarmsim.core from build-debug/python (built with ASan and
# UBSan) ahead of the source package, the ASan runtime preloaded into the plain interpreter
# (and so into every process it starts) with libstdc++ (else ASan cannot intercept the C++
# throws of extension modules loaded later), CPython's memory at exit not leak-checked,
# UBSan findings fatal, with the suppressions CTest's debug preset uses (CMakePresets.json;
# docs/development.md, "Sanitizers").
SANITIZE_PYTHON_ENV = env PYTHONPATH=$(CURDIR)/build-debug/python \
  LD_PRELOAD="$(shell $(CXX) -print-file-name=libasan.so) $(shell $(CXX) -print-file-name=libstdc++.so)" \
  ASAN_OPTIONS=detect_leaks=0 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$(CURDIR)/tests/sanitizers/ubsan.supp
PYTHON_ENV = $(if $(filter debug,$(PRESET)),$(SANITIZE_PYTHON_ENV))

.PHONY: setup build run test test-sanitize fuzz baselines bench clean

setup:
	@scripts/setup-deps.sh

build: setup
	@cmake --preset $(PRESET) $(if $(WERROR),-DSWARMSIM_WERROR=$(WERROR)) >/dev/null
	@cmake --build --preset $(PRESET)

run: build
	@build/bin/swarmsim run scenarios/quickstart.yaml --out $(OUT)

test: build
	@ctest --preset $(PRESET)
	@SWARMSIM_BIN=$(CURDIR)/$(BUILD_DIR)/bin/swarmsim tests/netns-exec.sh $(PYTHON_ENV) .venv/bin/python -m pytest -q -p no:cacheprovider bindings/python/tests

test-sanitize:
	@$(MAKE) --no-print-directory test PRESET=debug

fuzz: setup
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz
	@FUZZ_SECONDS=$(FUZZ_SECONDS) tests/fuzz/run.sh build-fuzz $(FUZZ_TARGETS)

baselines: build
	@for f in tests/baselines/*.json; do \
	  tests/netns-exec.sh $(BUILD_DIR)/bin/swarmsim check --baseline $$f --record \
	    --out $(BUILD_DIR)/test-runs/baselines || exit 1; \
	done

bench: build
	@bench/run-all.sh

clean:
	rm -rf build build-debug build-fuzz
