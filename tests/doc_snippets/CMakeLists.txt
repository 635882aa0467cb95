# The C++ snippets of README.md and doc/*.md (cmake/doc_snippets.cmake),
# compiled as an outside project against the installed package, as a reader
# of the manual would build them. SNIPPET_DIR holds the extracted sources.
cmake_minimum_required(VERSION 3.20)
project(polyblend_doc_snippets LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(polyblend 0.1 CONFIG REQUIRED)
file(GLOB snippets ${SNIPPET_DIR}/*.cpp)
if(NOT snippets)
  message(FATAL_ERROR "no snippets in ${SNIPPET_DIR}")
endif()
add_library(doc_snippets OBJECT ${snippets})
target_link_libraries(doc_snippets PRIVATE polyblend::polyblend polyblend::pictures)
# Warnings are errors, but for the variables a snippet shows and leaves unused.
target_compile_options(doc_snippets PRIVATE -Wall -Wextra -Werror -Wno-unused-variable -Wno-unused-but-set-variable)
