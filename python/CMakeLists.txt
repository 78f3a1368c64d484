# The Python package `footing` (docs/python.md): the compiled core `footing._footing` (pybind11,
# src/*.cpp: thin users of include/footing/) and the pure-Python layer (footing/*.py, *.pyi).
# The build tree's `python/` folder is an importable package folder:
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import footing"
# `cmake --install` puts the package in FOOTING_PYTHON_INSTALL_DIR under the prefix.

pybind11_add_module(footing_python MODULE
  src/module.cpp src/scenario.cpp src/pose.cpp src/sweep.cpp src/simulate.cpp)
set_target_properties(footing_python PROPERTIES
  OUTPUT_NAME _footing
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/footing")
# The libraries' objects, with yaml-cpp as a shared library: the command line's libyaml-cpp.a
# (FOOTING_STATIC_RUNTIME) is not position-independent code, which a shared object needs.
target_sources(footing_python PRIVATE $<TARGET_OBJECTS:footing_core> $<TARGET_OBJECTS:footing_io>
                                      $<TARGET_OBJECTS:footing_report>)
target_include_directories(footing_python PRIVATE "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(footing_python PRIVATE Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json
                                             yaml-cpp ${FOOTING_FMT} Threads::Threads PkgConfig::CAIRO)
footing_target_options(footing_python)
target_compile_definitions(footing_python PRIVATE FOOTING_VERSION="${PROJECT_VERSION}")
footing_lto(footing_python)
# A shared object takes position-independent code only: the libraries it links are built so
# (without semantic interposition, so they optimise as the executables' code does).
set_target_properties(footing_core footing_io footing_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(part footing_core footing_io footing_report)
  target_compile_options(${part} PRIVATE -fno-semantic-interposition)
endforeach()

# The pure-Python files beside the module, so the build tree imports as the installed package.
set(FOOTING_PYTHON_FILES __init__.py _values.py plot.py py.typed __init__.pyi _footing.pyi plot.pyi)
set(copied "")
foreach(file ${FOOTING_PYTHON_FILES})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/footing/${file}")
  add_custom_command(OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/footing/${file}" "${out}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/footing/${file}")
  list(APPEND copied "${out}")
endforeach()
add_custom_target(footing_python_files ALL DEPENDS ${copied})
add_dependencies(footing_python footing_python_files)

if(FOOTING_INSTALL)
  install(TARGETS footing_python LIBRARY DESTINATION "${FOOTING_PYTHON_INSTALL_DIR}/footing")
  list(TRANSFORM FOOTING_PYTHON_FILES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/footing/")
  install(FILES ${FOOTING_PYTHON_FILES} DESTINATION "${FOOTING_PYTHON_INSTALL_DIR}/footing")
endif()
