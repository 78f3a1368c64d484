cmake_minimum_required(VERSION 3.25)
project(footing VERSION 0.2.0 LANGUAGES CXX)

# For footing's own targets only (this directory scope): a project that adds footing with
# add_subdirectory keeps its own settings; the libraries ask their users for C++20 themselves.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Tests and benchmarks build where footing is the top-level project, or where asked for.
option(FOOTING_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(FOOTING_BUILD_BENCH "Build the benchmarks" OFF)
option(FOOTING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOOTING_WARNINGS_AS_ERRORS "Make footing's warnings errors" ${PROJECT_IS_TOP_LEVEL})
option(FOOTING_INSTALL "Install the headers, libraries, command line and CMake package" ${PROJECT_IS_TOP_LEVEL})
option(FOOTING_BUILD_FUZZ "Build the libFuzzer harnesses (clang++; the fuzz preset, fuzz/)" OFF)

set(FOOTING_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(FOOTING_WARNINGS_AS_ERRORS)
  list(APPEND FOOTING_WARNINGS -Werror)
endif()
set(FOOTING_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
if(FOOTING_SANITIZE)
  # GCC 12 reports false "may be used uninitialized" in the standard library under the sanitizers.
  list(APPEND FOOTING_WARNINGS -Wno-maybe-uninitialized)
endif()
# footing's compile options, on each of its own targets (libraries, command line, tests,
# benchmarks) and on no one else's. Deterministic floating point: no contraction into FMA, so
# results do not depend on the build; it is compiled into the libraries, so their users need not
# share it.
function(footing_target_options target)
  target_compile_options(${target} PRIVATE -ffp-contract=off ${FOOTING_WARNINGS})
  if(FOOTING_SANITIZE)
    target_compile_options(${target} PRIVATE ${FOOTING_SANITIZE_FLAGS})
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Release builds optimise across translation units (link-time optimisation): small functions of
# one module inline into another (docs/performance.md says how much). The libraries' objects
# hold both LTO bytecode and ordinary code (fat LTO objects), so the command line and the
# benchmarks link with LTO (footing_lto below) while the test executables, and
# programs built on the installed libraries, link the ordinary code, each without an LTO link of
# its own. The command line's tests run the LTO build.
option(FOOTING_LTO "Link the command line and the benchmarks with link-time optimisation in Release" ON)
set(FOOTING_LTO_ACTIVE OFF)
if(FOOTING_LTO AND NOT FOOTING_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT FOOTING_LTO_ACTIVE OUTPUT lto_output LANGUAGES CXX)
  if(NOT FOOTING_LTO_ACTIVE)
    message(STATUS "footing: link-time optimisation unavailable, building without it: ${lto_output}")
  endif()
endif()
# Links `target` with LTO where it is active (its objects from footing's libraries are fat LTO
# objects).
function(footing_lto target)
  if(FOOTING_LTO_ACTIVE)
    target_link_options(${target} PRIVATE -flto=auto -ffp-contract=off)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# Binding the symbols of libstdc++, libfmt and libyaml-cpp is most of a short run's start
# (docs/performance.md). With this option the command line carries them in: the C++ runtime linked statically, Debian's libyaml-cpp.a (the same
# package as the shared library), fmt compiled from its headers. Every target uses the same fmt
# and yaml-cpp (FOOTING_FMT, FOOTING_YAML), so no program mixes two builds of either.
option(FOOTING_STATIC_RUNTIME "Link the command line with the C++ runtime, fmt and yaml-cpp built in" ON)
set(FOOTING_FMT fmt::fmt)
set(FOOTING_YAML yaml-cpp)
set(FOOTING_STATIC_RUNTIME_ACTIVE OFF)
if(FOOTING_STATIC_RUNTIME AND NOT FOOTING_SANITIZE)
  get_target_property(yaml_location yaml-cpp LOCATION)
  get_filename_component(yaml_dir "${yaml_location}" DIRECTORY)
  find_library(FOOTING_YAML_ARCHIVE NAMES libyaml-cpp.a HINTS "${yaml_dir}" NO_DEFAULT_PATH)
  if(FOOTING_YAML_ARCHIVE)
    add_library(footing_yaml_archive STATIC IMPORTED)
    get_target_property(yaml_includes yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
    set_target_properties(footing_yaml_archive PROPERTIES IMPORTED_LOCATION "${FOOTING_YAML_ARCHIVE}")
    if(yaml_includes)
      set_target_properties(footing_yaml_archive PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${yaml_includes}")
    endif()
    set(FOOTING_FMT fmt::fmt-header-only)
    set(FOOTING_YAML footing_yaml_archive)
    set(FOOTING_STATIC_RUNTIME_ACTIVE ON)
  else()
    message(STATUS "footing: no libyaml-cpp.a beside ${yaml_location}; the command line links the shared libraries")
  endif()
endif()
# Links `target` with the C++ runtime built in where FOOTING_STATIC_RUNTIME is active.
function(footing_static_runtime target)
  if(FOOTING_STATIC_RUNTIME_ACTIVE)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()

# The Python package (python/, docs/python.md), where pybind11 is installed. Built for Debian's
# interpreter by default, the one python3-pybind11 and python3-numpy belong to (another
# `python3` may come first on PATH): -DFOOTING_PYTHON=/path/to/python3 picks another.
set(footing_python_default /usr/bin/python3)
if(NOT EXISTS "${footing_python_default}")
  find_program(footing_python_default NAMES python3 NO_CACHE)
endif()
set(FOOTING_PYTHON "${footing_python_default}" CACHE FILEPATH "The Python the package is built for")
set(Python_EXECUTABLE "${FOOTING_PYTHON}")
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
# Under the sanitizers (the sanitize and fuzz presets) the module would need their runtime
# loaded before the interpreter.
set(footing_python_found OFF)
if(pybind11_FOUND AND NOT FOOTING_SANITIZE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(footing_python_found ON)
endif()
option(FOOTING_BUILD_PYTHON "Build the Python package (needs pybind11)" ${footing_python_found})
if(FOOTING_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "footing: FOOTING_BUILD_PYTHON needs pybind11 for ${FOOTING_PYTHON} "
                      "(Debian: python3-pybind11 pybind11-dev)")
endif()
set(FOOTING_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python package, under the prefix")

add_subdirectory(src)
add_subdirectory(apps/footing)
if(FOOTING_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FOOTING_INSTALL)
  include(cmake/install.cmake)
endif()

if(PROJECT_IS_TOP_LEVEL)
  # footing sweep against the Python references (bench/reference/README.md): single thread, timed.
  # `cmake --build --preset release --target python_reference`; needs Debian's python3-numpy,
  # python3-scipy and python3-yaml (scripts/install-deps.sh).
  add_custom_target(python_reference
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/bench/reference/compare.py"
            --footing "$<TARGET_FILE:footing_cli>"
    DEPENDS footing_cli
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    USES_TERMINAL)
endif()

if(FOOTING_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(GLPK REQUIRED)
  add_subdirectory(tests)
endif()
if(FOOTING_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
