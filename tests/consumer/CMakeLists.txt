# A project of a user's that builds against an installed uavsim (find_package) or a source
# tree (add_subdirectory, with -DUAVSIM_SOURCE=...). tests/consumer/consumer_test.sh drives it.
cmake_minimum_required(VERSION 3.22)
project(uavsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
if(UAVSIM_SOURCE)
  set(UAVSIM_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(UAVSIM_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  add_subdirectory(${UAVSIM_SOURCE} uavsim)
else()
  find_package(uavsim 0.2 CONFIG REQUIRED)
endif()
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE uavsim::planning uavsim::sim)
# The planning library alone (Eigen only): quick to build from a source tree.
add_executable(consumer_planning consumer_planning.cc)
target_link_libraries(consumer_planning PRIVATE uavsim::planning)
# The controllers alone (Eigen and Clp).
add_executable(consumer_control consumer_control.cc)
target_link_libraries(consumer_control PRIVATE uavsim::control)
