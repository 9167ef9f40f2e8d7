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

# The installed package works for a downstream project (find_package(libmatch)).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
