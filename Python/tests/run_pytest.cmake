# Runs one pytest file against the module in MODULE_DIR, for CTest. pytest exits 5 when it collects
# no test: that is a failure here, said in words, so a suite that lost its tests cannot pass.
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${MODULE_DIR} ARCO=${ARCO} ARCO_SCORES=${SCORES}
                        PYTHONDONTWRITEBYTECODE=1
                        ${PYTHON} -m pytest -q -p no:cacheprovider ${TEST_FILE}
                RESULT_VARIABLE status)
if(status EQUAL 5)
  message(FATAL_ERROR "${TEST_FILE}: pytest collected no tests (exit status 5)")
elseif(NOT status EQUAL 0)
  message(FATAL_ERROR "${TEST_FILE}: pytest failed (exit status ${status})")
endif()
