cmake_minimum_required(VERSION 3.16)
project(libmatch VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solvers are unusable without optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(LIBMATCH_BUILD_PYTHON "Build the Python module (skipped when pybind11 or NumPy is missing)" ON)
option(LIBMATCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LIBMATCH_BUILD_APPS "Build the command-line programs" ON)
option(LIBMATCH_BUILD_BENCHMARKS "Build the benchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer settings, the one definition used by the whole
# sanitized build (LIBMATCH_SANITIZE) and by the sanitized parser subset (tests/: test_sanitized).
set(LIBMATCH_SANITIZER_COMPILE_OPTIONS
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(LIBMATCH_SANITIZER_LINK_OPTIONS -fsanitize=address,undefined)
# Eigen switches EIGEN_MALLOC_ALREADY_ALIGNED off under ASan and then offsets its blocks by hand,
# but Debian's (uninstrumented) libceres was built with it on: matrices Ceres allocates and we
# free (GradientChecker::ProbeResults) would go through the other allocator (ASan: bad free).
# On x86-64 glibc's and ASan's malloc both return 16-byte-aligned blocks, Eigen's default here
# (tests/util/eigen_allocation_test.cc checks both).
set(LIBMATCH_SANITIZER_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)
# Everything built with the sanitizers (scripts/test.sh --sanitize).
option(LIBMATCH_SANITIZE "Build with ASan + UBSan" OFF)
if(LIBMATCH_SANITIZE)
  add_compile_options(${LIBMATCH_SANITIZER_COMPILE_OPTIONS})
  add_link_options(${LIBMATCH_SANITIZER_LINK_OPTIONS})
  add_compile_definitions(${LIBMATCH_SANITIZER_DEFINITIONS})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# CGAL is only used inside a few .cc files (the *_cgal.cc object library below).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(LIBMATCH_WARNINGS -Wall -Wextra)

add_subdirectory(libmatch)
if(LIBMATCH_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(LIBMATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIBMATCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(LIBMATCH_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  endif()
endif()

# ---- install / export: find_package(libmatch) for downstream projects ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS libmatch ${LIBMATCH_LAYER_TARGETS} EXPORT libmatchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Public headers only: each module's internal/ folder stays in the source tree.
install(DIRECTORY libmatch/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/libmatch
        FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
install(EXPORT libmatchTargets NAMESPACE libmatch::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libmatch)
configure_package_config_file(cmake/libmatchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/libmatchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libmatch)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/libmatchConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/libmatchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/libmatchConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libmatch)
