# Each example is a short complete program; ctest runs it on bundled shapes
# and the manual shows the picture it writes.
set(SETS "${PROJECT_SOURCE_DIR}/tests/data/sets")
set(PICTURES "${CMAKE_CURRENT_BINARY_DIR}")

function(polyblend_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE polyblend::polyblend polyblend::pictures)
  add_test(NAME example_${name} COMMAND ${name} ${ARGN})
endfunction()

polyblend_example(build_and_verify "${PICTURES}/bird-donkey-levels.svg"
  "${SETS}/paper-bird-donkey-n200/mdi-bird.poly" "${SETS}/paper-bird-donkey-n200/mdi-donkey.poly")
polyblend_example(blend_three_shapes "${PICTURES}/dog-duck-turkey-strip.svg"
  "${SETS}/paper-dog-duck-turkey-n250/mdi-dog-side.poly" "${SETS}/paper-dog-duck-turkey-n250/mdi-duck.poly"
  "${SETS}/paper-dog-duck-turkey-n250/mdi-turkey.poly")
set(SPECS "${CMAKE_CURRENT_SOURCE_DIR}/specs")
polyblend_example(part_swap "${SPECS}/turkey-with-duck-head.json" "${PICTURES}/part-swap-sigma.svg")
polyblend_example(morph_with_influence "${SPECS}/dog-to-duck-via-turkey.json" "${PICTURES}/morph-influence.svg")
polyblend_example(turning_distance "${PICTURES}/turning-distance.svg"
  "${SETS}/animals-fa-fish-dove-crow-n200/fa-dove.poly" "${SETS}/animals-fa-fish-dove-crow-n200/fa-crow.poly")
set(SHAPES "${CMAKE_CURRENT_SOURCE_DIR}/shapes")
polyblend_example(read_wkt_and_svg "${PICTURES}/star-heart-blend.svg" "${SHAPES}/star.wkt" "${SHAPES}/heart.svg")
