# One concept per file; every module is a folder, every layer (layers.cmake) a static library
# libmatch::<layer> linking the layer below; libmatch::libmatch is all of them. Sources are
# collected by folder so that adding a file needs no edit here. Files named *_cgal.cc are the only
# ones that include CGAL: each layer's form an object library with CGAL's flags
# (-frounding-math), kept out of everything else.
include(GNUInstallDirs)
include(${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# Every module folder belongs to exactly one layer.
file(GLOB module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(layered_modules)
foreach(layer ${LIBMATCH_LAYERS})
  list(APPEND layered_modules ${LIBMATCH_LAYER_${layer}})
endforeach()
foreach(dir ${module_dirs})
  get_filename_component(module ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT module IN_LIST layered_modules)
    message(FATAL_ERROR "libmatch/${module}/ is in no layer: add it to libmatch/layers.cmake")
  endif()
endforeach()

set(LIBMATCH_LAYER_TARGETS)
set(lower_layer)
foreach(layer ${LIBMATCH_LAYERS})
  set(sources)
  foreach(module ${LIBMATCH_LAYER_${layer}})
    file(GLOB_RECURSE module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cc)
    list(APPEND sources ${module_sources})
  endforeach()
  set(cgal_sources ${sources})
  list(FILTER cgal_sources INCLUDE REGEX "_cgal\\.cc$")
  list(FILTER sources EXCLUDE REGEX "_cgal\\.cc$")

  set(target libmatch_${layer})
  add_library(${target} STATIC ${sources})
  add_library(libmatch::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME match_${layer} EXPORT_NAME ${layer})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${lower_layer} Eigen3::Eigen Ceres::ceres Threads::Threads)
  target_compile_options(${target} PRIVATE ${LIBMATCH_WARNINGS})
  if(cgal_sources)
    add_library(${target}_cgal OBJECT ${cgal_sources})
    target_include_directories(${target}_cgal PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target}_cgal PRIVATE CGAL::CGAL Eigen3::Eigen Ceres::ceres)
    target_compile_options(${target}_cgal PRIVATE ${LIBMATCH_WARNINGS})
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:${target}_cgal>)
    # CGAL itself is header-only; its objects need only GMP/MPFR at link time.
    target_link_libraries(${target} PRIVATE gmp mpfr)
  endif()
  list(APPEND LIBMATCH_LAYER_TARGETS ${target})
  set(lower_layer ${target})
endforeach()
# CGAL 5.5's Eigen_sparse_matrix() leaves m_is_symmetric uninitialised and Heat_method_3's build()
# swaps such a default-constructed member (CGAL/Eigen_sparse_matrix.h:107), so UBSan's bool check
# aborts on the indeterminate byte inside CGAL's own code; the value is overwritten before use.
# Sanitizer suppressions cannot stop an -fno-sanitize-recover abort, so this one file (the only
# user of Heat_method_3) drops just that check; ASan and the rest of UBSan stay on.
if(LIBMATCH_SANITIZE)
  set_source_files_properties(eval/heat_geodesics_cgal.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=bool)
endif()
# util/inline_openmp_regions.cc looks up the OpenMP runtime CHOLMOD loaded (dlsym).
target_link_libraries(libmatch_core PRIVATE ${CMAKE_DL_LIBS})
# Only the driver reads YAML.
target_link_libraries(libmatch_driver PRIVATE yaml-cpp)

add_library(libmatch INTERFACE)
add_library(libmatch::libmatch ALIAS libmatch)
set_target_properties(libmatch PROPERTIES EXPORT_NAME libmatch)
target_link_libraries(libmatch INTERFACE ${lower_layer})
set(LIBMATCH_LAYER_TARGETS ${LIBMATCH_LAYER_TARGETS} PARENT_SCOPE)
