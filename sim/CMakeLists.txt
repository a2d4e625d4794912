# The simulator: adapts the outside world (YAML, meshes, Bullet, FCL) to planning and control.
file(GLOB UAVSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(uavsim_sim STATIC ${UAVSIM_SIM_SOURCES})
target_include_directories(uavsim_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(uavsim_sim
  PUBLIC uavsim_planning uavsim_control Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::BULLET fcl ccd assimp::assimp Threads::Threads)
