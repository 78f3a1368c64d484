# A program built on the installed footing (docs/library.md):
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=<footing's prefix>
#   cmake --build build/example && build/example/slope_mu_star 15
cmake_minimum_required(VERSION 3.25)
project(footing_example LANGUAGES CXX)

# The core alone needs only Eigen and Boost; without COMPONENTS every part is loaded.
find_package(footing 0.2 CONFIG REQUIRED COMPONENTS core)

add_executable(slope_mu_star slope_mu_star.cpp)
target_link_libraries(slope_mu_star PRIVATE footing::core)
