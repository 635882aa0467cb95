# Instrumentation for the reliability builds (doc/reliability.md).
#
# POLYBLEND_SANITIZE: every target with AddressSanitizer and
# UndefinedBehaviorSanitizer; undefined behaviour aborts instead of printing
# and going on, so that a test that meets it fails.
#
# POLYBLEND_FUZZ: the same sanitizers plus libFuzzer's coverage
# instrumentation; the fuzz targets link libFuzzer's main (fuzz/CMakeLists.txt).
set(POLYBLEND_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
if(POLYBLEND_SANITIZE OR POLYBLEND_FUZZ)
  # -O1 keeps the instrumented tests fast enough while the reports stay readable.
  add_compile_options(${POLYBLEND_SANITIZER_FLAGS} -O1 -g)
  add_link_options(${POLYBLEND_SANITIZER_FLAGS})
endif()
if(POLYBLEND_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POLYBLEND_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
