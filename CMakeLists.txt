cmake_minimum_required(VERSION 3.20)
project(polyblend VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYBLEND_BUILD_TESTS "Build the test suite" ON)
option(POLYBLEND_BUILD_EXAMPLES "Build the examples" ON)
option(POLYBLEND_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLYBLEND_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(POLYBLEND_PORTABLE_LANES "Blend with plain C++ lanes even where SSE2 is there (src/blend/Lanes.h)" OFF)
include(cmake/sanitizers.cmake)

# Position-independent code by default, so that the static libraries link
# into shared plugins too; BUILD_SHARED_LIBS=ON builds shared libraries.
if(NOT DEFINED CMAKE_POSITION_INDEPENDENT_CODE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# Position-independent code may otherwise not inline or specialise a
# library's own functions, as if another library could replace them; none
# does, and the blend is measurably faster for it.
add_compile_options($<$<AND:$<COMPILE_LANGUAGE:CXX>,$<BOOL:${CMAKE_POSITION_INDEPENDENT_CODE}>>:-fno-semantic-interposition>)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(pugixml 1.13 REQUIRED)
# The turning distance's FFT (header-only, MPL2; doc/turning_function.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Three libraries, one per world (doc/index.md):
#  - polyblend::numeric: points in doubles, correspondence, the numeric copy
#    of a hierarchy, weights, the blend and its repair, files in and out.
#    No CGAL, GMP or Cairo in its interface, its compile or its link.
#  - polyblend::polyblend: the exact construction and verification (CGAL),
#    with the default kernels instantiated once; the handover header joins it
#    to the numeric world.
#  - polyblend::pictures: SVG and PNG pictures, the only user of Cairo.
add_library(polyblend_numeric
  # base: topology, simplicity, measures
  src/base/Hierarchy_topology.cpp
  src/base/exact_segments.cpp
  src/base/Simplicity_sweep.cpp
  src/base/check_simple.cpp
  src/base/check_valid.cpp
  src/base/shape_measures.cpp
  src/base/version.cpp
  # correspondence: turning functions, resampling
  src/correspondence/Turning_function_2.cpp
  src/correspondence/resample.cpp
  src/correspondence/corresponding_shapes.cpp
  # blend: the numeric copy, weights, the blend and its repair (the ring, the
  # pull-back, the level changes and the end of a frame in repair/)
  src/blend/Numeric_hierarchy.cpp
  src/blend/Weight_field.cpp
  src/blend/Blender.cpp
  src/blend/Relaxation.cpp
  src/blend/Level_repair.cpp
  src/blend/repair/Indexed_ring.cpp
  src/blend/repair/Pull_back.cpp
  src/blend/repair/Level_changes.cpp
  src/blend/repair/finish.cpp
  # io: files in and out
  src/io/text_file.cpp
  src/io/poly.cpp
  src/io/wkt_reader.cpp
  src/io/wkt.cpp
  src/io/svg_path.cpp
  src/io/svg_document.cpp
  src/io/cgal_polygon.cpp
  src/io/shape_file.cpp
  src/io/hierarchy_json.cpp
  src/io/blend_spec.cpp
)
add_library(polyblend::numeric ALIAS polyblend_numeric)
set_target_properties(polyblend_numeric PROPERTIES EXPORT_NAME numeric)
# polyblend/version.h is generated from the project's version.
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/polyblend/version.h @ONLY)
target_include_directories(polyblend_numeric PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# The private headers, by stage: never installed.
target_include_directories(polyblend_numeric PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Header-only and used in src/ only: nothing of them is exported.
target_link_libraries(polyblend_numeric PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:Boost::headers>)
# The SVG document reader's XML parser: a static polyblend_numeric passes it
# on to the link of its users (cmake/polyblendConfig.cmake.in finds it).
target_link_libraries(polyblend_numeric PRIVATE pugixml::pugixml)
target_compile_options(polyblend_numeric PRIVATE -Wall -Wextra)
# The frame's four-slot lanes (src/blend/Lanes.h) pass 32-byte vectors
# between inline functions of this one file; GCC's notes that such calls
# change ABI with AVX concern calls between files built differently, which
# these never are.
set_source_files_properties(src/blend/Blender.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
if(POLYBLEND_PORTABLE_LANES)
  target_compile_definitions(polyblend_numeric PRIVATE POLYBLEND_PORTABLE_LANES)
endif()

add_library(polyblend
  src/hierarchy/largest_turning_distance.cpp
  src/hierarchy/Compatible_hierarchy_2.cpp
  src/hierarchy/verify_hierarchy.cpp
  # the front door: Morph, Spec_morph
  src/morph/Morph.cpp
  src/morph/Spec_morph.cpp
)
add_library(polyblend::polyblend ALIAS polyblend)
target_link_libraries(polyblend PUBLIC polyblend_numeric CGAL::CGAL Threads::Threads)
target_compile_options(polyblend PRIVATE -Wall -Wextra)

add_library(polyblend_pictures
  src/pictures/svg.cpp
  src/pictures/png.cpp
)
add_library(polyblend::pictures ALIAS polyblend_pictures)
set_target_properties(polyblend_pictures PROPERTIES EXPORT_NAME pictures)
target_link_libraries(polyblend_pictures PUBLIC polyblend_numeric PRIVATE PkgConfig::CAIRO)
target_compile_options(polyblend_pictures PRIVATE -Wall -Wextra)

# The page of `polyblend view` is compiled into the binary (no files to find
# at run time, and nothing but these can be served).
set(POLYBLEND_WEB_FILES index.html view.css view.js)
list(TRANSFORM POLYBLEND_WEB_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/web/ OUTPUT_VARIABLE POLYBLEND_WEB_PATHS)
string(REPLACE ";" "," POLYBLEND_WEB_FILE_LIST "${POLYBLEND_WEB_FILES}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
          -DBASE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DFILES=${POLYBLEND_WEB_FILE_LIST}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${POLYBLEND_WEB_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the page of polyblend view" VERBATIM)

# What the subcommands share, and the view server, as a library the tests link.
add_library(polyblend_cli_support STATIC
  src/cli/shape_files.cpp
  src/cli/session.cpp
  src/cli/command_support.cpp
  src/cli/view_server.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
)
target_include_directories(polyblend_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(polyblend_cli_support PUBLIC polyblend polyblend_pictures CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json Boost::headers Threads::Threads)
target_compile_options(polyblend_cli_support PRIVATE -Wall -Wextra)

add_executable(polyblend_cli
  src/cli/main.cpp
  src/cli/heap.cpp
  src/cli/commands.cpp
  src/cli/hierarchy.cpp
  src/cli/verify.cpp
  src/cli/blend.cpp
  src/cli/morph.cpp
  src/cli/check.cpp
  src/cli/distance.cpp
  src/cli/stats.cpp
  src/cli/resample.cpp
  src/cli/eval.cpp
  src/cli/view.cpp
)
set_target_properties(polyblend_cli PROPERTIES OUTPUT_NAME polyblend)
target_link_libraries(polyblend_cli PRIVATE polyblend_cli_support)
target_compile_options(polyblend_cli PRIVATE -Wall -Wextra)

# The manual: the pages in doc/ and the reference of the public headers,
# built by Doxygen into the build directory (`cmake --build build --target doc`).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(POLYBLEND_DOXYFILE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile)
  configure_file(doc/Doxyfile.in ${POLYBLEND_DOXYFILE} @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${POLYBLEND_DOXYFILE}
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/doc -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_doxygen.cmake
    COMMENT "Building the manual with Doxygen" VERBATIM)
endif()

# Installation: headers, libraries, CLI and the CMake package, one export
# set per library so that find_package(polyblend CONFIG COMPONENTS numeric)
# looks for none of CGAL, GMP and Cairo (cmake/polyblendConfig.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(POLYBLEND_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/polyblend)
foreach(component numeric exact pictures)
  if(component STREQUAL "exact")
    set(target polyblend)
  else()
    set(target polyblend_${component})
  endif()
  install(TARGETS ${target} EXPORT polyblend_${component}_targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT polyblend_${component}_targets NAMESPACE polyblend:: DESTINATION ${POLYBLEND_CMAKE_DIR})
endforeach()
# Shared libraries carry the version in their names; the ABI may change with
# every minor version while the major is 0.
# Each finds the others beside it wherever the prefix is.
# A shared library exports its public API only (cmake/exports.map).
foreach(target polyblend_numeric polyblend polyblend_pictures)
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} INSTALL_RPATH "$ORIGIN")
  if(BUILD_SHARED_LIBS)
    target_link_options(${target} PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/exports.map")
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/exports.map)
  endif()
endforeach()
# The installed command finds the installed shared libraries beside it.
set_target_properties(polyblend_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS polyblend_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/polyblend DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/polyblend/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/polyblend)
# The .pc files find the prefix from where they are, so that an install
# with --prefix (or a moved prefix) needs no reconfiguring.
file(RELATIVE_PATH POLYBLEND_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" POLYBLEND_PC_TO_PREFIX "${POLYBLEND_PC_TO_PREFIX}")
foreach(name polyblend polyblend-numeric polyblend-pictures)
  configure_file(cmake/${name}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${name}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
configure_package_config_file(cmake/polyblendConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/polyblendConfig.cmake
  INSTALL_DESTINATION ${POLYBLEND_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/polyblendConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/polyblendConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/polyblendConfigVersion.cmake
  DESTINATION ${POLYBLEND_CMAKE_DIR})

if(POLYBLEND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
find_package(benchmark QUIET)
# Timings of instrumented code say nothing, so the sanitizer builds skip the benchmarks.
if(benchmark_FOUND AND NOT POLYBLEND_SANITIZE AND NOT POLYBLEND_FUZZ)
  add_subdirectory(bench)
endif()
if(POLYBLEND_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(POLYBLEND_FUZZ)
  add_subdirectory(fuzz)
endif()
