# a project outside brio that uses an installed libqcon
cmake_minimum_required(VERSION 3.20)
project(qcon_consumer LANGUAGES CXX)
find_package(qcon 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_link_libraries(consumer PRIVATE qcon::qcon)
