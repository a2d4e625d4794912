# Planners, grids and trajectories: Eigen only, no simulator dependency.
file(GLOB UAVSIM_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(uavsim_planning STATIC ${UAVSIM_PLANNING_SOURCES})
target_include_directories(uavsim_planning PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(uavsim_planning PUBLIC Eigen3::Eigen)
# Header-only and used in sources only: nothing for the installed package to find.
target_link_libraries(uavsim_planning PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann>)
uavsim_precompile(uavsim_planning)
