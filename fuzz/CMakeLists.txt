# libFuzzer targets (doc/reliability.md). Each gets a seed corpus in the
# build folder, put together here from the test data, the examples and the
# seeds in fuzz/seeds, and a short smoke run as a test (label "fuzz").

set(POLYBLEND_FUZZ_SMOKE_SECONDS 15 CACHE STRING "Length of each fuzz target's smoke run in ctest")

# Copies `files` into the seed folder of `name`, each under its path below the
# repository with '/' replaced, so that files of one name in different
# folders stay apart.
function(polyblend_fuzz_seeds name)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  file(MAKE_DIRECTORY ${dir})
  foreach(file IN LISTS ARGN)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${file})
    string(REPLACE "/" "_" flat ${relative})
    configure_file(${file} ${dir}/${flat} COPYONLY)
  endforeach()
endfunction()

function(polyblend_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE polyblend::polyblend)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  file(GLOB committed ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*)
  polyblend_fuzz_seeds(${name} ${committed} ${ARGN})
  # New inputs go to corpus/, the seeds stay as they are; a crash is written
  # to artifacts/ for its regression test.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  file(MAKE_DIRECTORY ${corpus} ${artifacts})
  add_test(NAME fuzz_smoke_${name}
    COMMAND fuzz_${name} -max_total_time=${POLYBLEND_FUZZ_SMOKE_SECONDS} -timeout=20 -rss_limit_mb=2048
            -artifact_prefix=${artifacts}/${name}- ${corpus} ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  set_tests_properties(fuzz_smoke_${name} PROPERTIES LABELS fuzz)
endfunction()

# The .poly files of the test data, but not the 20,000-vertex ones: libFuzzer
# works best on small inputs.
file(GLOB_RECURSE poly_files ${PROJECT_SOURCE_DIR}/tests/data/*.poly)
set(small_poly_files)
foreach(file IN LISTS poly_files)
  file(SIZE ${file} bytes)
  if(bytes LESS 65536)
    list(APPEND small_poly_files ${file})
  endif()
endforeach()
file(GLOB spec_files ${PROJECT_SOURCE_DIR}/examples/specs/*.json)
file(GLOB wkt_files ${PROJECT_SOURCE_DIR}/examples/shapes/*.wkt)

polyblend_fuzz_target(poly_reader ${small_poly_files})
polyblend_fuzz_target(wkt_reader ${wkt_files})
polyblend_fuzz_target(svg_path)
polyblend_fuzz_target(blend_spec ${spec_files})
target_compile_definitions(fuzz_blend_spec PRIVATE POLYBLEND_FUZZ_SPEC_DIR="${PROJECT_SOURCE_DIR}/examples/specs")
polyblend_fuzz_target(hierarchy_json)
polyblend_fuzz_target(construct_blend)
polyblend_fuzz_target(resample)
polyblend_fuzz_target(turning_distance)
file(GLOB svg_files ${PROJECT_SOURCE_DIR}/examples/shapes/*.svg ${PROJECT_SOURCE_DIR}/tests/data/svg/*.svg)
polyblend_fuzz_target(svg_document ${svg_files})
file(GLOB_RECURSE dat_files ${PROJECT_SOURCE_DIR}/tests/data/cgal/*.dat)
polyblend_fuzz_target(cgal_polygon ${dat_files})
polyblend_fuzz_target(spec_blend ${spec_files})
target_compile_definitions(fuzz_spec_blend PRIVATE POLYBLEND_FUZZ_SPEC_DIR="${PROJECT_SOURCE_DIR}/examples/specs")
polyblend_fuzz_target(view_request)
target_link_libraries(fuzz_view_request PRIVATE polyblend_cli_support)
target_compile_definitions(fuzz_view_request PRIVATE POLYBLEND_FUZZ_SPEC_DIR="${PROJECT_SOURCE_DIR}/examples/specs")
