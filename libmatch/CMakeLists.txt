# One concept per file; every module is a folder. Sources are collected by folder so that adding a
# file needs no edit here. Files named *_cgal.cc are the only ones that include CGAL: they form an
# object library with CGAL's flags (-frounding-math), kept out of everything else.
file(GLOB_RECURSE LIBMATCH_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
set(LIBMATCH_CGAL_SOURCES ${LIBMATCH_ALL_SOURCES})
list(FILTER LIBMATCH_CGAL_SOURCES INCLUDE REGEX "_cgal\\.cc$")
set(LIBMATCH_SOURCES ${LIBMATCH_ALL_SOURCES})
list(FILTER LIBMATCH_SOURCES EXCLUDE REGEX "_cgal\\.cc$")

add_library(libmatch STATIC ${LIBMATCH_SOURCES})
add_library(libmatch::libmatch ALIAS libmatch)
set_target_properties(libmatch PROPERTIES OUTPUT_NAME match EXPORT_NAME libmatch)
target_include_directories(libmatch PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(libmatch PUBLIC Eigen3::Eigen Ceres::ceres Threads::Threads
                               PRIVATE yaml-cpp)
target_compile_options(libmatch PRIVATE ${LIBMATCH_WARNINGS})

if(LIBMATCH_CGAL_SOURCES)
  add_library(libmatch_cgal OBJECT ${LIBMATCH_CGAL_SOURCES})
  target_include_directories(libmatch_cgal PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(libmatch_cgal PRIVATE CGAL::CGAL Eigen3::Eigen Ceres::ceres)
  target_compile_options(libmatch_cgal PRIVATE ${LIBMATCH_WARNINGS})
  target_sources(libmatch PRIVATE $<TARGET_OBJECTS:libmatch_cgal>)
  # CGAL itself is header-only; its objects need only GMP/MPFR at link time.
  target_link_libraries(libmatch PRIVATE gmp mpfr)
endif()
