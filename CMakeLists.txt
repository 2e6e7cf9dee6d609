cmake_minimum_required(VERSION 3.25)
project(Vesalius VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VES_STRICT "Treat warnings as errors" OFF)
option(VES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VES_BUILD_TESTS "Build the test suite" ON)
option(VES_FUZZ "Build the libFuzzer targets (clang only); skips the app, the tools, the GL tests and the benchmarks" OFF)

add_library(ves_warnings INTERFACE)
target_compile_options(ves_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
  -Wcast-align -Woverloaded-virtual $<$<BOOL:${VES_STRICT}>:-Werror>)

if(VES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Fuzzing: every target (the core included) gets coverage instrumentation and ASan + UBSan, so
# libFuzzer sees the edges of the code under test; only the fuzz executables link libFuzzer itself.
if(VES_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VES_FUZZ needs clang (libFuzzer); use the 'fuzz' preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
find_package(glm REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Freetype REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML)
find_package(GDCM 3.0 REQUIRED) # imported targets gdcmMSFF, gdcmDSED, gdcmCommon with their include dirs

include(cmake/Embed.cmake)

add_subdirectory(src/core)
# The fuzz build holds the core and the fuzz targets only: it needs neither Qt nor GL.
if(NOT VES_FUZZ)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test)
  add_subdirectory(src/render)
  add_subdirectory(src/tools)
  add_subdirectory(src/app)
  add_subdirectory(bench)
  include(cmake/Packaging.cmake)
endif()

if(VES_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
