# Controllers: Eigen, and COIN-OR Clp (private: the MPC's QP); no simulator dependency.
file(GLOB UAVSIM_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(uavsim_control STATIC ${UAVSIM_CONTROL_SOURCES})
uavsim_precompile(uavsim_control)
target_include_directories(uavsim_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(uavsim_control PUBLIC Eigen3::Eigen)
target_link_libraries(uavsim_control PRIVATE PkgConfig::CLP)
