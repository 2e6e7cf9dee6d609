# Drives CMake only. `make run` and `make test` are the two commands of the README.
PRESET ?= strict
BUILD_DIR := $(if $(filter sanitize,$(PRESET)),build-sanitize,build)
JOBS ?= $(shell nproc)

.PHONY: deps configure build run test test-sanitize clean format

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

run: build
	./$(BUILD_DIR)/bin/vesalius $(ARGS)

test: build
	@./scripts/run-tests.sh $(PRESET)

test-sanitize:
	@$(MAKE) --no-print-directory test PRESET=sanitize

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-sanitize
