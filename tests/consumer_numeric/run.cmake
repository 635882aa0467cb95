# Installs polyblend into a fresh prefix, writes a hierarchy file with the
# CLI, builds the numeric-only consumer against the prefix and runs it; then
# checks that neither the consumer nor the numeric library carries anything
# of CGAL, GMP, MPFR or Cairo. Variables: BUILD_DIR, SOURCE_DIR, WORK_DIR,
# CLI, NM, CXX, SHAPE_DIR (a folder of corresponding .poly files). Last, the
# same consumer is compiled by hand with the flags of pkg-config's
# polyblend-numeric, and run.
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
file(REMOVE_RECURSE "${WORK_DIR}")
file(GLOB shapes "${SHAPE_DIR}/*.poly")
set(prefix "${WORK_DIR}/prefix")
set(exe "${WORK_DIR}/build/numeric_consumer")
polyblend_run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
polyblend_run_step(${CLI} hierarchy --kernel epeck -o ${WORK_DIR}/h.json ${shapes})
polyblend_run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
                   -DCMAKE_BUILD_TYPE=Release)
polyblend_run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
polyblend_run_step(${exe} ${WORK_DIR}/h.json ${shapes})

file(GET_RUNTIME_DEPENDENCIES EXECUTABLES "${exe}" RESOLVED_DEPENDENCIES_VAR libraries)
foreach(library IN LISTS libraries)
  if(library MATCHES "gmp|mpfr|cairo|CGAL")
    message(FATAL_ERROR "the numeric consumer links ${library}")
  endif()
endforeach()
file(GLOB archive "${prefix}/lib*/libpolyblend_numeric.a")
execute_process(COMMAND "${NM}" -C "${archive}" OUTPUT_VARIABLE symbols RESULT_VARIABLE result)
if(NOT result EQUAL 0 OR symbols STREQUAL "")
  message(FATAL_ERROR "cannot list the symbols of ${archive}")
endif()
if(symbols MATCHES "CGAL::|__gmp|mpfr_")
  message(FATAL_ERROR "the numeric library uses CGAL, GMP or MPFR: ${CMAKE_MATCH_0}")
endif()

file(GLOB_RECURSE pc_files "${prefix}/*/polyblend-numeric.pc")
list(GET pc_files 0 pc_file)
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
foreach(module polyblend-numeric polyblend polyblend-pictures)
  polyblend_run_step(pkg-config --exists --print-errors ${module})
endforeach()
execute_process(COMMAND pkg-config --static --cflags --libs polyblend-numeric OUTPUT_VARIABLE flags
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "pkg-config polyblend-numeric failed")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
polyblend_run_step(${CXX} -std=c++17 -O1 ${SOURCE_DIR}/main.cpp ${flags} -o ${WORK_DIR}/pc_consumer)
polyblend_run_step(${WORK_DIR}/pc_consumer ${WORK_DIR}/h.json ${shapes})
