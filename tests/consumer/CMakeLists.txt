# An outside project using the installed polyblend package.
cmake_minimum_required(VERSION 3.20)
project(polyblend_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(polyblend 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE polyblend::polyblend)
# The static libraries linked into a shared plugin, which a program loads.
add_library(plugin SHARED plugin.cpp)
target_link_libraries(plugin PRIVATE polyblend::polyblend)
add_executable(plugin_user plugin_user.cpp)
target_link_libraries(plugin_user PRIVATE plugin)
