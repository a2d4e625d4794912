# uavsim::ompl: OMPL's library as an imported target. OMPL's CMake config sets variables only
# (and Debian's OMPL_LIBRARIES also names Boost's development links, which libompl-dev does not
# install); a target keeps every absolute path out of the exported uavsimTargets.cmake. Included
# by the build and by the installed uavsimConfig.cmake, after find_package(ompl).
if(NOT TARGET uavsim::ompl)
  find_library(UAVSIM_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
  add_library(uavsim::ompl UNKNOWN IMPORTED GLOBAL)
  set_target_properties(uavsim::ompl PROPERTIES IMPORTED_LOCATION "${UAVSIM_OMPL_LIBRARY}")
endif()
