# Drives CMake only. `make run` and `make test` are the two commands of the README.
#   make test          everything CI runs: the suite (strict build), the suite again under
#                      ASan + UBSan + LeakSanitizer (build-sanitize/), and the fuzz targets
#                      (clang + libFuzzer, build-fuzz/: regressions, then 30 s of fuzzing each)
#   make test-quick    the suite in the strict build only (the everyday loop)
#   make test-sanitize / make test-fuzz   one of the two extra jobs alone
PRESET ?= strict
BUILD_DIR := $(if $(filter sanitize,$(PRESET)),build-sanitize,build)
JOBS ?= $(shell nproc)

.PHONY: deps configure build run test test-quick test-sanitize test-fuzz clean format

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

run: build
	./$(BUILD_DIR)/bin/vesalius $(ARGS)

test-quick: build
	@./scripts/run-tests.sh $(PRESET)

test: test-quick
	@$(MAKE) --no-print-directory test-sanitize
	@$(MAKE) --no-print-directory test-fuzz

test-sanitize:
	@$(MAKE) --no-print-directory test-quick PRESET=sanitize

test-fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@ctest --preset fuzz -j $(JOBS)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-sanitize build-fuzz
