# Installs polyblend into a fresh prefix, then configures, builds and runs the
# consumer project against it. Variables: BUILD_DIR, SOURCE_DIR, WORK_DIR.
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
file(REMOVE_RECURSE "${WORK_DIR}")
polyblend_run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
polyblend_run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                   -DCMAKE_BUILD_TYPE=Release)
polyblend_run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
polyblend_run_step(${WORK_DIR}/build/consumer)
polyblend_run_step(${WORK_DIR}/build/plugin_user)
