# The two commands of the quick start, and their parts.
#   make run    install dependencies, build, run scenarios/quickstart.yaml
#   make test   install dependencies, build, run every test
PRESET ?= release
OUT ?= runs/quickstart

.PHONY: setup build run test bench clean

setup:
	@scripts/setup-deps.sh

build: setup
	@cmake --preset $(PRESET) >/dev/null
	@cmake --build --preset $(PRESET)

run: build
	@build/bin/swarmsim run scenarios/quickstart.yaml --out $(OUT)

test: build
	@ctest --preset $(PRESET)

bench: build
	@bench/run-all.sh

clean:
	rm -rf build build-debug
