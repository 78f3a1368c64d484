file(GLOB FOOTING_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(footing_cli ${FOOTING_APP_SOURCES})
set_target_properties(footing_cli PROPERTIES OUTPUT_NAME footing RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
# Every part of the library: the commands read scenarios (io), write figures and reports
# (report) and serve the viewer (viewer).
target_link_libraries(footing_cli PRIVATE footing_core footing_io footing_report footing_viewer
                                          CLI11::CLI11 ${FOOTING_FMT})
footing_target_options(footing_cli)
target_compile_definitions(footing_cli PRIVATE FOOTING_VERSION="${PROJECT_VERSION}")
footing_lto(footing_cli)
footing_static_runtime(footing_cli)
