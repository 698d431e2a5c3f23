# a project outside brio that uses an installed libbrio
cmake_minimum_required(VERSION 3.20)
project(brio_consumer LANGUAGES CXX)
find_package(brio 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_link_libraries(consumer PRIVATE brio::brio)
