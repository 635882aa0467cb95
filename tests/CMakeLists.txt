find_package(GTest REQUIRED)
include(GoogleTest)

set(POLYBLEND_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(polyblend_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE polyblend::polyblend polyblend::pictures GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE POLYBLEND_TEST_DATA_DIR="${POLYBLEND_TEST_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# A test that reaches private headers (src/): the blend's triangle formulas,
# the numeric stage's exact predicates, the parts of the repair.
function(polyblend_private_test name)
  polyblend_test(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
endfunction()

polyblend_test(test_hierarchy hierarchy/test_hierarchy.cpp)
polyblend_test(test_local_tests hierarchy/test_local_tests.cpp)
polyblend_private_test(test_blender blend/test_blender.cpp)
polyblend_private_test(test_blender_corpus blend/test_blender_corpus.cpp)
polyblend_test(test_verify hierarchy/test_verify.cpp)
polyblend_test(test_ring_hierarchy hierarchy/test_ring_hierarchy.cpp)
polyblend_test(test_input io/test_input.cpp)
polyblend_test(test_turning_function correspondence/test_turning_function.cpp)
polyblend_test(test_weight_field blend/test_weight_field.cpp)
polyblend_test(test_blend_spec io/test_blend_spec.cpp)
target_link_libraries(test_blend_spec PRIVATE nlohmann_json::nlohmann_json)
polyblend_test(test_cli cli/test_cli.cpp)
target_compile_definitions(test_cli PRIVATE POLYBLEND_CLI="$<TARGET_FILE:polyblend_cli>")
add_dependencies(test_cli polyblend_cli)
polyblend_test(test_size_restriction hierarchy/test_size_restriction.cpp)

# The installed package works for an outside project. Not in a sanitizer
# build: the package does not carry the sanitizer runtime to its users.
if(NOT POLYBLEND_SANITIZE)
  add_test(NAME installed_package_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(installed_package_consumer PROPERTIES FIXTURES_SETUP installed_package)
  # A consumer that only blends hierarchy files needs no CGAL, GMP or Cairo.
  add_test(NAME installed_numeric_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer_numeric
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_numeric -DCLI=$<TARGET_FILE:polyblend_cli> -DNM=${CMAKE_NM}
            -DCXX=${CMAKE_CXX_COMPILER}
            -DSHAPE_DIR=${POLYBLEND_TEST_DATA_DIR}/sets/paper-bird-donkey-n200 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_numeric/run.cmake)
endif()
polyblend_private_test(test_check_simple base/test_check_simple.cpp)
polyblend_test(test_shape_validity base/test_shape_validity.cpp)
# CGAL 5.5's arrangements, under its validation of polygons with holes,
# downcast a face iterator's base to a type the object does not have
# (Arrangement_2_iterators.h:458), which -fsanitize=vptr reports. Only this
# test uses them; every other check of the sanitizers stays on for it.
if(POLYBLEND_SANITIZE OR POLYBLEND_FUZZ)
  target_compile_options(test_shape_validity PRIVATE -fno-sanitize=vptr)
endif()
polyblend_test(test_wkt_svg io/test_wkt_svg.cpp)
polyblend_test(test_svg_document io/test_svg_document.cpp)
polyblend_test(test_cgal_polygon io/test_cgal_polygon.cpp)
polyblend_test(test_correspondence correspondence/test_correspondence.cpp)
polyblend_test(test_morph morph/test_morph.cpp)
polyblend_private_test(test_repair blend/test_repair.cpp)

# Every public API item is documented, the pages have no broken references,
# and every link of the generated manual leads to a file and an anchor that
# are there (checked by the plain build; the sanitizers have nothing to say
# about it).
if(TARGET doc AND NOT POLYBLEND_SANITIZE)
  add_test(NAME doc_has_no_warnings
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${POLYBLEND_DOXYFILE}
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/doc -DFAIL_ON_WARNINGS=ON -P ${PROJECT_SOURCE_DIR}/cmake/run_doxygen.cmake)
  set_tests_properties(doc_has_no_warnings PROPERTIES FIXTURES_SETUP manual)
  add_test(NAME doc_links_resolve
    COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${CMAKE_CURRENT_BINARY_DIR}/doc/html
            -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_links.cmake)
  set_tests_properties(doc_links_resolve PROPERTIES FIXTURES_REQUIRED manual)
endif()

# Every C++ snippet of the manual compiles against the installed package
# (cmake/doc_snippets.cmake extracts them; tests/doc_snippets builds them
# in the prefix that installed_package_consumer installs).
include(${PROJECT_SOURCE_DIR}/cmake/doc_snippets.cmake)
file(GLOB doc_pages ${PROJECT_SOURCE_DIR}/doc/*.md)
polyblend_doc_snippets(OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/doc_snippets
  PAGES ${PROJECT_SOURCE_DIR}/README.md ${doc_pages} SOURCES doc_snippet_sources)
if(NOT POLYBLEND_SANITIZE)
  add_test(NAME doc_snippets_compile
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/doc_snippets_build
            -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/doc_snippets -DSNIPPET_DIR=${CMAKE_CURRENT_BINARY_DIR}/doc_snippets
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_snippets/run.cmake)
  set_tests_properties(doc_snippets_compile PROPERTIES FIXTURES_REQUIRED installed_package)
endif()

# Every C++ file is laid out as .clang-format says.
find_program(POLYBLEND_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(POLYBLEND_CLANG_FORMAT)
  add_test(NAME layout_is_clang_formatted
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${POLYBLEND_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
endif()

# polyblend view: the server's API in-process, then the page in a real browser.
polyblend_test(test_view_server cli/test_view_server.cpp)
# The server's tests talk to it through an independent HTTP client.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(test_view_server PRIVATE polyblend_cli_support PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)

# Playwright (tests/browser, `npm ci`) drives Debian's Chromium against
# `polyblend view`; without either the test reports itself skipped (77).
find_program(POLYBLEND_NODE node)
if(POLYBLEND_NODE)
  add_test(NAME view_browser
    COMMAND ${POLYBLEND_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/view.test.mjs
            --cli $<TARGET_FILE:polyblend_cli> --data ${POLYBLEND_TEST_DATA_DIR}
            --examples ${PROJECT_SOURCE_DIR}/examples --work ${CMAKE_CURRENT_BINARY_DIR}/view_browser)
  set_tests_properties(view_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
else()
  add_test(NAME view_browser COMMAND ${CMAKE_COMMAND} -E echo "no node")
  set_tests_properties(view_browser PROPERTIES DISABLED TRUE)
endif()
polyblend_test(test_hostile_input reliability/test_hostile_input.cpp)
polyblend_test(test_robustness reliability/test_robustness.cpp)
polyblend_test(test_cancellation reliability/test_cancellation.cpp)

# The long property run: built with the tests, run by hand (doc/reliability.md).
add_executable(property_run reliability/property_run.cpp)
target_link_libraries(property_run PRIVATE polyblend::polyblend)
target_include_directories(property_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(property_run PRIVATE POLYBLEND_TEST_DATA_DIR="${POLYBLEND_TEST_DATA_DIR}")

# The inputs the fuzz targets found, replayed through the targets in every build.
file(GLOB fuzz_target_sources ${PROJECT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
polyblend_test(test_fuzz_regressions reliability/test_fuzz_regressions.cpp ${fuzz_target_sources})
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(test_fuzz_regressions PRIVATE polyblend_cli_support)
target_compile_definitions(test_fuzz_regressions PRIVATE POLYBLEND_FUZZ_REPLAY
  POLYBLEND_FUZZ_SPEC_DIR="${PROJECT_SOURCE_DIR}/examples/specs"
  POLYBLEND_FUZZ_SEED_DIR="${PROJECT_SOURCE_DIR}/fuzz/seeds")
