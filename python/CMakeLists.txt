# The Python package `libmatch` (pybind11 + NumPy): built into build/python/libmatch/, importable
# with PYTHONPATH=build/python, installed into the Python site directory under the install prefix.
#
# The interpreter is Python_EXECUTABLE when given, else the first of `python3` on PATH and
# /usr/bin/python3 that can import NumPy and has its C headers: a pyenv or conda python first on
# PATH usually lacks the Debian NumPy, and a module built for it could not be used or tested.
if(NOT Python_EXECUTABLE)
  find_program(LIBMATCH_PATH_PYTHON3 NAMES python3 NO_CACHE)
  foreach(candidate ${LIBMATCH_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(
        COMMAND "${candidate}" -c
                "import numpy, os, sysconfig; assert os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h'))"
        RESULT_VARIABLE unusable OUTPUT_QUIET ERROR_QUIET)
      if(unusable EQUAL 0)
        set(Python_EXECUTABLE "${candidate}" CACHE FILEPATH "Python interpreter for the libmatch module")
        break()
      endif()
    endif()
  endforeach()
endif()
if(NOT Python_EXECUTABLE)
  message(STATUS "libmatch Python module: skipped (no python3 with NumPy and headers; install python3-numpy python3-dev)")
  return()
endif()

# pybind11: Debian's CMake package, or the one that comes with the interpreter's pybind11 module.
execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pybind11; print(pybind11.get_cmake_dir())"
                OUTPUT_VARIABLE pybind11_module_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET HINTS "${pybind11_module_dir}")
if(NOT pybind11_FOUND)
  message(STATUS "libmatch Python module: skipped (pybind11 not found; install pybind11-dev)")
  return()
endif()
message(STATUS "libmatch Python module: ${Python_EXECUTABLE} (Python ${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# No link-time optimisation: it would redo the whole static library at every link of the module.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_libmatch MODULE libmatch_py.cc)
target_link_libraries(_libmatch PRIVATE libmatch::libmatch)
target_compile_definitions(_libmatch PRIVATE LIBMATCH_VERSION="${PROJECT_VERSION}")
target_compile_options(_libmatch PRIVATE ${LIBMATCH_WARNINGS})
set(LIBMATCH_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/libmatch)
set_target_properties(_libmatch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LIBMATCH_PYTHON_PACKAGE_DIR})
file(GLOB LIBMATCH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libmatch/*.py)
foreach(source ${LIBMATCH_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${LIBMATCH_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# Install: into the site directory of the interpreter's scheme, relative to the prefix (Debian:
# lib/python3/dist-packages). `pip install .` (setup.py) takes the module from the build tree instead.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
          "import sysconfig as s; n = 'deb_system' if 'deb_system' in s.get_scheme_names() else 'posix_prefix'; print(s.get_path('platlib', n, vars={'platbase': '.', 'base': '.'}))"
  OUTPUT_VARIABLE LIBMATCH_PYTHON_INSTALL_DIR_DEFAULT OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^\\./" "" LIBMATCH_PYTHON_INSTALL_DIR_DEFAULT "${LIBMATCH_PYTHON_INSTALL_DIR_DEFAULT}")
set(LIBMATCH_PYTHON_INSTALL_DIR "${LIBMATCH_PYTHON_INSTALL_DIR_DEFAULT}" CACHE STRING
    "Where `cmake --install` puts the libmatch package (relative: under the install prefix)")
install(TARGETS _libmatch LIBRARY DESTINATION ${LIBMATCH_PYTHON_INSTALL_DIR}/libmatch COMPONENT python)
install(FILES ${LIBMATCH_PYTHON_SOURCES} DESTINATION ${LIBMATCH_PYTHON_INSTALL_DIR}/libmatch COMPONENT python)

# The pytest suite, run by ctest.
if(LIBMATCH_BUILD_TESTS)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(pytest_missing EQUAL 0)
    add_test(NAME python_tests
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_tests PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;LIBMATCH_BIN_DIR=${PROJECT_BINARY_DIR}/bin;LIBMATCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      TIMEOUT 600)
    # A sanitized module loads into an uninstrumented python: the ASan runtime must come first
    # (else it aborts at import), and libstdc++ must be there before it starts, or its
    # __cxa_throw interceptor finds nothing and aborts at the first C++ exception.
    if(LIBMATCH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                      OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      set_property(TEST python_tests APPEND PROPERTY ENVIRONMENT "LD_PRELOAD=${asan_runtime}:${cxx_runtime}")
    endif()
  else()
    message(STATUS "libmatch Python tests: skipped (install python3-pytest)")
  endif()
endif()
