# An outside project that only blends hierarchy files: it asks for the
# numeric component alone, and must build where CGAL cannot be found.
cmake_minimum_required(VERSION 3.20)
project(polyblend_numeric_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_DISABLE_FIND_PACKAGE_CGAL ON)
find_package(polyblend 0.1 CONFIG REQUIRED COMPONENTS numeric)
if(TARGET polyblend::polyblend OR TARGET polyblend::pictures)
  message(FATAL_ERROR "the numeric component brought in the exact or the pictures library")
endif()
add_executable(numeric_consumer main.cpp)
target_link_libraries(numeric_consumer PRIVATE polyblend::numeric)
