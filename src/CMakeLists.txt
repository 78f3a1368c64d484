# The library in four parts a user picks from (docs/library.md), each a static library
# footing::<part> built from its modules' folders (every src/<module>/*.cpp) with its public
# headers from include/footing/:
#   core    model, terrain, pose, statics, dynamics and analysis: the standard library, Eigen and
#           Boost's headers only
#   io      scenario YAML, the typed sweep and map (their columns and the field setter are io's),
#           the leg planner (on the sweep's threads),
#           JSON/CSV/.npy writers, the built-in examples
#   report  SVG figures, the HTML report and the paper figures (SVG and PDF, with cairo)
#   viewer  the HTTP server and its page
set(FOOTING_PARTS core io report viewer)
set(FOOTING_core_MODULES terrain robot pose statics dynamics analysis numeric geometry stand)
set(FOOTING_core_HEADERS
    analysis.hpp dynamics.hpp error.hpp geometry.hpp model.hpp pose.hpp robot.hpp statics.hpp
    terrain.hpp stand.hpp)
set(FOOTING_io_MODULES io sweep plan)
set(FOOTING_io_HEADERS output.hpp plan.hpp scenario.hpp sweep.hpp table_writer.hpp)
set(FOOTING_report_MODULES report)
set(FOOTING_report_HEADERS figures.hpp paper_figures.hpp report.hpp)
set(FOOTING_viewer_MODULES server)
set(FOOTING_viewer_HEADERS server.hpp)

# A module folder or public header in no part would silently be left out of the library.
file(GLOB module_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*")
file(GLOB public_headers RELATIVE "${PROJECT_SOURCE_DIR}/include/footing" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/include/footing/*")
foreach(part ${FOOTING_PARTS})
  list(REMOVE_ITEM module_dirs ${FOOTING_${part}_MODULES})
  list(REMOVE_ITEM public_headers ${FOOTING_${part}_HEADERS})
endforeach()
list(REMOVE_ITEM module_dirs CMakeLists.txt)
if(module_dirs OR public_headers)
  message(FATAL_ERROR "footing: ${module_dirs} ${public_headers} in none of the library's parts: "
                      "add each to one part's list in src/CMakeLists.txt")
endif()

foreach(part ${FOOTING_PARTS})
  set(sources "")
  foreach(module ${FOOTING_${part}_MODULES})
    file(GLOB module_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
    list(APPEND sources ${module_sources})
  endforeach()
  list(TRANSFORM FOOTING_${part}_HEADERS PREPEND "${PROJECT_SOURCE_DIR}/include/footing/"
       OUTPUT_VARIABLE headers)
  add_library(footing_${part} STATIC ${sources})
  add_library(footing::${part} ALIAS footing_${part})
  set_target_properties(footing_${part} PROPERTIES EXPORT_NAME ${part})
  target_sources(footing_${part} PUBLIC FILE_SET HEADERS BASE_DIRS "${PROJECT_SOURCE_DIR}/include"
                 FILES ${headers})
  # Private headers: src/<module>/*.hpp, included as "<module>/x.hpp".
  target_include_directories(footing_${part} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_features(footing_${part} PUBLIC cxx_std_20)
  footing_target_options(footing_${part})
  if(FOOTING_SANITIZE)
    # A sanitized archive needs the sanitizers' runtimes wherever it is linked.
    target_link_options(footing_${part} INTERFACE -fsanitize=address,undefined)
  endif()
  if(FOOTING_LTO_ACTIVE)
    target_compile_options(footing_${part} PRIVATE -flto=auto -ffat-lto-objects)
  endif()
endforeach()

# core: Eigen in its headers (Vec2); Boost.Math and Boost.Odeint (headers) in its sources only.
target_link_libraries(footing_core PUBLIC Eigen3::Eigen PRIVATE Boost::headers)

# io: its headers write nlohmann::ordered_json and read core's types.
file(GLOB FOOTING_EXAMPLES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*.yaml")
set(FOOTING_EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/builtin_examples.cpp")
add_custom_command(
  OUTPUT "${FOOTING_EMBEDDED}"
  COMMAND ${CMAKE_COMMAND} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples -DOUT=${FOOTING_EMBEDDED}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  DEPENDS ${FOOTING_EXAMPLES} ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  COMMENT "Embedding examples/*.yaml")
target_sources(footing_io PRIVATE "${FOOTING_EMBEDDED}")
# The sweep's threads in its sources only.
target_link_libraries(footing_io PUBLIC footing_core nlohmann_json::nlohmann_json
                                 PRIVATE ${FOOTING_FMT} Threads::Threads)
if(FOOTING_YAML STREQUAL "yaml-cpp")
  target_link_libraries(footing_io PRIVATE yaml-cpp)
else()
  # Debian's libyaml-cpp.a here; the installed library asks its users for the yaml-cpp package
  # (the same version, as a shared library).
  set_property(TARGET footing_io APPEND PROPERTY LINK_LIBRARIES ${FOOTING_YAML})
  set_property(TARGET footing_io APPEND PROPERTY INTERFACE_LINK_LIBRARIES
               "$<BUILD_INTERFACE:$<LINK_ONLY:${FOOTING_YAML}>>"
               "$<INSTALL_INTERFACE:$<LINK_ONLY:yaml-cpp>>")
endif()

# report: its header takes io's Scenario; cairo (Debian's libcairo2-dev) writes the PDF figures.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
target_link_libraries(footing_report PUBLIC footing_io PRIVATE ${FOOTING_FMT} PkgConfig::CAIRO)

# viewer: Boost.Beast over Boost.Asio, with its page carried in.
set(FOOTING_PAGE "${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp")
add_custom_command(
  OUTPUT "${FOOTING_PAGE}"
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/server/viewer.html -DOUT=${FOOTING_PAGE} -DNAME=kViewerPage
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/viewer.html ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the viewer page")
target_sources(footing_viewer PRIVATE "${FOOTING_PAGE}")
# viewer: its header names io's ScenarioSource.
target_link_libraries(footing_viewer PUBLIC footing_io
                                     PRIVATE footing_report footing_core Boost::headers
                                             ${FOOTING_FMT} nlohmann_json::nlohmann_json Threads::Threads)

# Every part, for footing's own tests and benchmarks (not installed).
add_library(footing INTERFACE)
target_link_libraries(footing INTERFACE footing_core footing_io footing_report footing_viewer)

# For the install rules (cmake/install.cmake).
set(FOOTING_PARTS ${FOOTING_PARTS} PARENT_SCOPE)
