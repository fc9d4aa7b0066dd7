# The Python module `arco`: the engine and the command line's own validation, bound with pybind11.
# It links arco_cli, the library the `arco` executable is made of, so a call from Python runs the
# same code, and refuses the same arguments, as the command it mirrors (docs/python.md).
file(GLOB ARCO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(arco_python MODULE NO_EXTRAS ${ARCO_PYTHON_SOURCES})
target_link_libraries(arco_python PRIVATE arco_cli)
target_compile_definitions(arco_python PRIVATE ARCO_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}")
# build/Python/arco.<abi>.so: PYTHONPATH=build/Python is enough to import it from the build tree.
set_target_properties(arco_python PROPERTIES OUTPUT_NAME arco LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# `cmake --install` puts it in the interpreter's site directory under the install prefix: on Debian
# lib/python3.X/dist-packages, so /usr/local/lib/python3.X/dist-packages, which python3 searches.
if(NOT ARCO_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import sysconfig; v = sysconfig.get_config_var('py_version_short'); print(f'lib/python{v}/dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else sysconfig.get_path('platlib', 'posix_prefix', {'platbase': '.', 'base': '.'})[2:])"
    OUTPUT_VARIABLE ARCO_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(ARCO_PYTHON_INSTALL_DIR "${ARCO_PYTHON_SITE}" CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
endif()
install(TARGETS arco_python LIBRARY DESTINATION ${ARCO_PYTHON_INSTALL_DIR} COMPONENT python)

# The pytest suites, one CTest test per file so they run in parallel. A file that collects no test
# (pytest's exit status 5) fails like any other: run_pytest.cmake says so by name.
if(ARCO_BUILD_TESTS)
  file(GLOB ARCO_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS ARCO_PYTHON_TESTS)
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name}
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DTEST_FILE=${test_file}
                     -DMODULE_DIR=$<TARGET_FILE_DIR:arco_python> -DARCO=$<TARGET_FILE:arco>
                     -DSCORES=${PROJECT_SOURCE_DIR}/Resources/scores
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.cmake)
  endforeach()
endif()
