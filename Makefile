# Drives CMake only. `make run` and `make test` are the two commands of the README.
#   make test          everything CI runs: the suite (strict build), the suite again under
#                      ASan + UBSan + LeakSanitizer (build-sanitize/), and the fuzz targets
#                      (clang + libFuzzer, build-fuzz/: regressions, then 30 s of fuzzing each)
#   make test-quick    the suite in the strict build only (the everyday loop)
#   make test-sanitize / make test-fuzz   one of the two extra jobs alone
#   make package       the Debian package vesalius_<version>_amd64.deb, here, from a Release build
#                      (build-release/: -O2 as Debian builds, no tests; cmake/Packaging.cmake says
#                      what goes in: the programs, their man pages, the desktop files and, when
#                      ../shared/data has it, the abdominal CT sample; the doc files of vesalius-changelog),
#                      checked by scripts/check-package.sh (lintian included)
PRESET ?= strict
BUILD_DIR := $(if $(filter sanitize,$(PRESET)),build-sanitize,build)
JOBS ?= $(shell nproc)
# The version, read from project() in CMakeLists.txt (the one place it is written).
VERSION := $(shell sed -n 's/^project.Vesalius VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
DEB := vesalius_$(VERSION)_amd64.deb

.PHONY: deps configure build run test test-quick test-sanitize test-fuzz package clean format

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

package: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS) --target vesalius vesalius-render vesalius-probe vesalius-man vesalius-render-man vesalius-changelog
	@cd build-release && cpack -G DEB >/dev/null
	@cp build-release/$(DEB) .
	@./scripts/check-package.sh $(DEB)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-sanitize build-fuzz build-release
