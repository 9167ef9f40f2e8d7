# ctest driver: install the build tree into a scratch prefix, then configure, build and run the
# consumer project against it. Fails on any step, if an internal header is installed or if a
# public one is missing.
set(prefix ${BINARY_DIR}/consumer-test/prefix)
set(build ${BINARY_DIR}/consumer-test/build)
file(REMOVE_RECURSE ${BINARY_DIR}/consumer-test)
foreach(step
    "${CMAKE_COMMAND};--install;${BINARY_DIR};--prefix;${prefix}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/tests/consumer;-B;${build};-DCMAKE_PREFIX_PATH=${prefix};-DCMAKE_BUILD_TYPE=Release"
    "${CMAKE_COMMAND};--build;${build}"
    "${build}/consumer")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
# Public headers are installed, internal ones (libmatch/<module>/internal/) are not.
set(include_dir ${prefix}/include/libmatch)
if(NOT EXISTS ${include_dir}/energy/shell_elements.h)
  message(FATAL_ERROR "public header energy/shell_elements.h is not installed in ${include_dir}")
endif()
if(NOT EXISTS ${SOURCE_DIR}/libmatch/energy/internal/step_terms.h)
  message(FATAL_ERROR "the internal header this test looks for has moved: update the test")
endif()
file(GLOB_RECURSE installed_internal ${include_dir}/*/internal/*)
if(EXISTS ${include_dir}/energy/internal/step_terms.h OR installed_internal)
  message(FATAL_ERROR "internal headers are installed: ${installed_internal}")
endif()
message(STATUS "consumer built and ran against the installed libmatch: ${out}")
