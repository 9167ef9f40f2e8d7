find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (data directory lookup, random meshes).
file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_library(libmatch_test_support STATIC ${SUPPORT_SOURCES})
target_link_libraries(libmatch_test_support PUBLIC libmatch::libmatch GTest::gtest)
target_include_directories(libmatch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(libmatch_test_support PUBLIC
  LIBMATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LIBMATCH_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One test program per module folder: tests/mesh/*_test.cc -> test_mesh.
file(GLOB TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND NOT dir MATCHES "/support$")
    get_filename_component(module ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cc)
    if(sources)
      add_executable(test_${module} ${sources})
      target_link_libraries(test_${module} PRIVATE libmatch_test_support GTest::gtest_main)
      target_compile_options(test_${module} PRIVATE ${LIBMATCH_WARNINGS})
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60
                           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    endif()
  endif()
endforeach()

# No module includes a higher layer's headers or another module's internal ones (libmatch/layers.cmake).
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

# The installed package works for a downstream project (find_package(libmatch)).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)

# The parsers once more, built with AddressSanitizer + UndefinedBehaviorSanitizer, under their unit
# tests and the mutation fuzzer (tests/fuzz): hostile input lands in exactly these files, and this
# build is small enough (~20 files) for every CI run. A whole sanitized build and suite:
# scripts/test.sh --sanitize (docs/robustness.md).
option(LIBMATCH_SANITIZED_PARSERS "Build and run test_sanitized (ASan+UBSan parsers, their tests, the fuzzer)" ON)
if(LIBMATCH_SANITIZED_PARSERS AND NOT LIBMATCH_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(PARSER_SOURCES
      util/parse.cc util/atomic_file.cc
      mesh/mesh_io.cc mesh/mesh_validation.cc mesh/triangle_mesh.cc mesh/surface_map.cc mesh/map_io.cc
      mesh/generators.cc
      init/landmark_files.cc init/landmarks.cc init/init_choices.cc
      energy/elastic_params.cc
      driver/config.cc driver/schedule.cc driver/checkpoint.cc driver/batch_manifest.cc)
  list(TRANSFORM PARSER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/libmatch/)
  set(PARSER_TESTS fuzz/fuzz_test.cc util/parse_test.cc util/eigen_allocation_test.cc
      mesh/mesh_io_test.cc mesh/map_io_test.cc
      mesh/triangle_mesh_test.cc driver/config_test.cc support/test_support.cc)
  list(TRANSFORM PARSER_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_executable(test_sanitized ${PARSER_TESTS} ${PARSER_SOURCES})
  target_include_directories(test_sanitized PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
  # The sanitizer settings of the whole sanitized build (CMakeLists.txt), Eigen's allocator included.
  target_compile_definitions(test_sanitized PRIVATE LIBMATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             LIBMATCH_BINARY_DIR="${PROJECT_BINARY_DIR}" ${LIBMATCH_SANITIZER_DEFINITIONS})
  target_compile_options(test_sanitized PRIVATE ${LIBMATCH_SANITIZER_COMPILE_OPTIONS} -O1 -g ${LIBMATCH_WARNINGS})
  target_link_options(test_sanitized PRIVATE ${LIBMATCH_SANITIZER_LINK_OPTIONS})
  target_link_libraries(test_sanitized PRIVATE GTest::gtest_main GTest::gtest Eigen3::Eigen Ceres::ceres
                        yaml-cpp Threads::Threads)
  add_test(NAME sanitized_parsers COMMAND test_sanitized)
  # Leak checking needs ptrace rights that containers often lack; memory errors and UB are the aim.
  set_tests_properties(sanitized_parsers PROPERTIES TIMEOUT 600 WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                       ENVIRONMENT "LIBMATCH_FUZZ_CASES=1000;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1")
endif()
