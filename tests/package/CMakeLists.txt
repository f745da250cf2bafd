# A project outside glissade that uses the installed controllers package, as a robot's own
# control loop would: find_package(glissade) and glissade::controllers, nothing else.
cmake_minimum_required(VERSION 3.22)
project(glissade_package_consumer LANGUAGES CXX)
find_package(glissade 0.1 REQUIRED)
add_executable(one_khz_loop one_khz_loop.cc)
target_link_libraries(one_khz_loop PRIVATE glissade::controllers)
