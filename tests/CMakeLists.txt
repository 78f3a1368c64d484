# One test executable per module folder: tests/<module>/*_test.cpp.
include(GoogleTest)
add_library(footing_test_support INTERFACE)
target_include_directories(footing_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
file(GLOB FOOTING_TEST_MODULES LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir ${FOOTING_TEST_MODULES})
  if(IS_DIRECTORY "${dir}")
    get_filename_component(module "${dir}" NAME)
    file(GLOB sources CONFIGURE_DEPENDS "${dir}/*_test.cpp")
    if(sources)
      add_executable(${module}_test ${sources})
      target_link_libraries(${module}_test PRIVATE footing footing_test_support GTest::gtest_main
                            GTest::gmock GLPK::GLPK Boost::headers ${FOOTING_FMT} nlohmann_json::nlohmann_json Threads::Threads)
      # Internal modules (numeric) are tested through their own headers.
      target_include_directories(${module}_test PRIVATE "${PROJECT_SOURCE_DIR}/src")
      footing_target_options(${module}_test)
      target_compile_definitions(${module}_test PRIVATE
        FOOTING_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FOOTING_BINARY_DIR="${PROJECT_BINARY_DIR}")
      gtest_discover_tests(${module}_test TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# The viewer in headless Chromium, driven by playwright-core with real key presses and mouse drags
# (tests/server/browser/; scripts/install-deps.sh installs its pinned node packages). It checks the
# page against `footing pose` and `footing draw` and measures the redraw latency. Speed targets are
# not asserted in tests: the 50 ms budget is checked by the documented command in docs/viewer.md,
# or here by setting the budgets below. Exit code 77, a skip, when the node packages are missing.
set(FOOTING_REDRAW_BUDGET_MS "" CACHE STRING
    "Bound the viewer's redraw on piecewise terrains, in ms (empty: measure it only)")
set(FOOTING_FOURIER_REDRAW_BUDGET_MS "" CACHE STRING
    "Also bound the viewer's redraw on the Fourier zig-zag, in ms (empty: measure it only)")
find_program(FOOTING_NODE node)
find_program(FOOTING_CHROMIUM chromium)
set(browser_dir "${CMAKE_CURRENT_SOURCE_DIR}/server/browser")
if(FOOTING_NODE)
  set(budget 0)
  if(NOT FOOTING_REDRAW_BUDGET_MS STREQUAL "")
    set(budget ${FOOTING_REDRAW_BUDGET_MS})
  endif()
  set(browser_args --footing "$<TARGET_FILE:footing_cli>" --out "${PROJECT_BINARY_DIR}/viewer" --budget-ms ${budget})
  if(FOOTING_CHROMIUM)
    list(APPEND browser_args --chromium "${FOOTING_CHROMIUM}")
  endif()
  if(NOT FOOTING_FOURIER_REDRAW_BUDGET_MS STREQUAL "")
    list(APPEND browser_args --fourier-budget-ms ${FOOTING_FOURIER_REDRAW_BUDGET_MS})
  endif()
  add_test(NAME server.Browser.PlaywrightDrivesTheViewer COMMAND "${FOOTING_NODE}" "${browser_dir}/viewer.test.mjs" ${browser_args})
else()
  add_test(NAME server.Browser.PlaywrightDrivesTheViewer
           COMMAND sh -c "echo 'SKIP: node is not installed (bash scripts/install-deps.sh installs it)'; exit 77")
endif()
# Alone: its latency measurement should not share the two cores with other tests.
set_tests_properties(server.Browser.PlaywrightDrivesTheViewer PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE LABELS browser)

# Where FOOTING_STATIC_RUNTIME is active (CMakeLists.txt), the command line carries its C++
# runtime, fmt and yaml-cpp: its dynamic section names the C library and none of those.
if(FOOTING_STATIC_RUNTIME_ACTIVE)
  find_program(FOOTING_READELF readelf REQUIRED)
  add_test(NAME cli.Build.TheCommandLineCarriesItsCxxRuntimeFmtAndYamlCpp
           COMMAND "${FOOTING_READELF}" --dynamic "$<TARGET_FILE:footing_cli>")
  set_tests_properties(cli.Build.TheCommandLineCarriesItsCxxRuntimeFmtAndYamlCpp PROPERTIES
    PASS_REGULAR_EXPRESSION "NEEDED[^\n]*libc\\.so"
    FAIL_REGULAR_EXPRESSION "libstdc\\+\\+|libgcc_s|libfmt|libyaml-cpp")
endif()

# CI's script with its steps stubbed: it stops at the first failing step, with that step's code
# (tests/ci/run_test.sh).
add_test(NAME ci.Run.StopsAtTheFirstFailingStepWithItsCode
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ci/run_test.sh" "${PROJECT_SOURCE_DIR}")

# The command line's outputs against tests/golden/ byte for byte: every example's pose JSON at
# three q, a .npy sweep and a map of every terrain type. `bash tests/golden/golden.sh
# build/release/footing --write` writes them anew (docs/testing.md).
add_test(NAME golden.Outputs.TheSameBytes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh" "$<TARGET_FILE:footing_cli>")

# Every C++ file as .clang-format lays it out (tests/format/check.sh).
find_program(FOOTING_CLANG_FORMAT clang-format REQUIRED)
add_test(NAME format.ClangFormat.EveryCppFile
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/format/check.sh" "${PROJECT_SOURCE_DIR}")

# The installed package (tests/install/): cmake --install into a prefix under the build tree,
# examples/cpp built against it and run (μ* on a slope against tan θ), and every installed header
# compiled on its own with its part's target.
if(FOOTING_INSTALL)
  include(GNUInstallDirs)
  set(install_work "${PROJECT_BINARY_DIR}/install-test")
  set(install_dir "${CMAKE_CURRENT_SOURCE_DIR}/install")
  add_test(NAME install.Package.InstallsHeadersLibrariesCommandAndConfig
           COMMAND bash "${install_dir}/install.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
                   "${install_work}/prefix" "${CMAKE_INSTALL_LIBDIR}")
  add_test(NAME install.Consumer.ExampleFindsThePackageAndMuStarIsTanTheta
           COMMAND bash "${install_dir}/consumer.sh" "${PROJECT_SOURCE_DIR}" "${install_work}/prefix"
                   "${install_work}/example" "${CMAKE_GENERATOR}" "${CMAKE_CXX_COMPILER}")
  add_test(NAME install.Headers.EachCompilesAlone
           COMMAND bash "${install_dir}/headers.sh" "${PROJECT_SOURCE_DIR}" "${install_work}/prefix"
                   "${install_work}/headers" "${CMAKE_GENERATOR}" "${CMAKE_CXX_COMPILER}")
  set_tests_properties(install.Package.InstallsHeadersLibrariesCommandAndConfig PROPERTIES
    FIXTURES_SETUP footing_installed)
  set_tests_properties(install.Consumer.ExampleFindsThePackageAndMuStarIsTanTheta
                       install.Headers.EachCompilesAlone PROPERTIES
    FIXTURES_REQUIRED footing_installed TIMEOUT 600)
endif()

# The Python package (python/, docs/python.md): each tests/python/test_NAME.py run by pytest as
# python.Pytest.NAME, importing the build tree's package and comparing with the command line;
# the notebook of examples/python/ executed by nbconvert, its figures written under the build
# folder. Under the sanitizers the package is not built (docs/testing.md) and the test says so.
if(FOOTING_BUILD_PYTHON)
  set(python_work "${PROJECT_BINARY_DIR}/python-tests")
  file(MAKE_DIRECTORY "${python_work}")
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "FOOTING_CLI=$<TARGET_FILE:footing_cli>"
                 "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(test ${python_tests})
    get_filename_component(name "${test}" NAME_WE)
    string(REGEX REPLACE "^test_" "" name "${name}")
    add_test(NAME python.Pytest.${name}
             COMMAND "${FOOTING_PYTHON}" -m pytest -q -p no:cacheprovider "${test}"
             WORKING_DIRECTORY "${python_work}")
    set_tests_properties(python.Pytest.${name} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
  endforeach()
  add_test(NAME python.Notebook.ExecutesAndWritesItsFigures
           COMMAND "${FOOTING_PYTHON}" -m jupyter nbconvert --to notebook --execute
                   --ExecutePreprocessor.timeout=600 --output-dir "${PROJECT_BINARY_DIR}/notebook"
                   "${PROJECT_SOURCE_DIR}/examples/python/footing_tour.ipynb"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}/examples/python")
  set_tests_properties(python.Notebook.ExecutesAndWritesItsFigures PROPERTIES
    ENVIRONMENT "${python_env};FOOTING_FIGURES=${PROJECT_BINARY_DIR}/notebook" TIMEOUT 600)
  if(FOOTING_INSTALL)
    add_test(NAME python.Install.ImportsFromThePrefix
             COMMAND "${FOOTING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/python/installed.py"
                     "${install_work}/prefix")
    set_tests_properties(python.Install.ImportsFromThePrefix PROPERTIES
      ENVIRONMENT "PYTHONPATH=${install_work}/prefix/${FOOTING_PYTHON_INSTALL_DIR}"
      FIXTURES_REQUIRED footing_installed)
  endif()
elseif(FOOTING_SANITIZE)
  add_test(NAME python.Pytest.NotBuiltUnderSanitizers
           COMMAND sh -c "echo 'SKIP: the Python package is not built with the sanitizers (docs/testing.md)'; exit 77")
  set_tests_properties(python.Pytest.NotBuiltUnderSanitizers PROPERTIES SKIP_RETURN_CODE 77)
endif()
