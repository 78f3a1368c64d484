# The library: one folder per module (terrain, robot, pose, statics, ...).
file(GLOB FOOTING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp")
add_library(footing STATIC ${FOOTING_SOURCES})
add_library(footing::footing ALIAS footing)
target_include_directories(footing PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                   PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(footing PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE Boost::headers fmt::fmt yaml-cpp)
target_compile_options(footing PRIVATE ${FOOTING_WARNINGS})
