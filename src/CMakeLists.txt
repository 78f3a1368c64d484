# The library: one folder per module (terrain, robot, pose, statics, ...).
file(GLOB FOOTING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp")
file(GLOB FOOTING_EXAMPLES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*.yaml")
set(FOOTING_EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/builtin_examples.cpp")
add_custom_command(
  OUTPUT "${FOOTING_EMBEDDED}"
  COMMAND ${CMAKE_COMMAND} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples -DOUT=${FOOTING_EMBEDDED}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  DEPENDS ${FOOTING_EXAMPLES} ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  COMMENT "Embedding examples/*.yaml")
set(FOOTING_PAGE "${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp")
add_custom_command(
  OUTPUT "${FOOTING_PAGE}"
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/server/viewer.html -DOUT=${FOOTING_PAGE} -DNAME=kViewerPage
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/viewer.html ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the viewer page")
add_library(footing STATIC ${FOOTING_SOURCES} "${FOOTING_EMBEDDED}" "${FOOTING_PAGE}")
add_library(footing::footing ALIAS footing)
target_include_directories(footing PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                   PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(footing PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE Boost::headers ${FOOTING_FMT} ${FOOTING_YAML} Threads::Threads)
target_compile_options(footing PRIVATE ${FOOTING_WARNINGS})
if(FOOTING_LTO_ACTIVE)
  target_compile_options(footing PRIVATE -flto=auto -ffat-lto-objects)
endif()
