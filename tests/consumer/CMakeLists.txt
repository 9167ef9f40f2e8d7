# A downstream project: finds the installed libmatch package and uses a public header.
cmake_minimum_required(VERSION 3.16)
project(libmatch_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(libmatch REQUIRED)
# The umbrella target and the layers it is made of (libmatch/layers.cmake).
foreach(layer core eval init driver)
  if(NOT TARGET libmatch::${layer})
    message(FATAL_ERROR "the installed package lacks the layer target libmatch::${layer}")
  endif()
endforeach()
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE libmatch::libmatch)
