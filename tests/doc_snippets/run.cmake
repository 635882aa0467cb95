# Configures and builds tests/doc_snippets against the installed package in
# PREFIX. Variables: BUILD_DIR, SOURCE_DIR, SNIPPET_DIR, PREFIX.
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
file(REMOVE_RECURSE "${BUILD_DIR}")
polyblend_run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR} -DCMAKE_PREFIX_PATH=${PREFIX}
                   -DSNIPPET_DIR=${SNIPPET_DIR} -DCMAKE_BUILD_TYPE=Release)
polyblend_run_step(${CMAKE_COMMAND} --build ${BUILD_DIR} -j2)
