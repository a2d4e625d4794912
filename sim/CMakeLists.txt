# The simulator: adapts the outside world (YAML, meshes, Bullet, FCL) to planning and control.
# Rooms, each its own library; a room includes only rooms listed before it:
#   sensors < physics < scenario < clearance < sampling < mapping < flight (this folder) < report
#   < batch < tune.
function(uavsim_room target)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  uavsim_precompile(${target})
endfunction()

add_subdirectory(sensors)
add_subdirectory(physics)
add_subdirectory(scenario)
add_subdirectory(clearance)
add_subdirectory(sampling)
add_subdirectory(mapping)

# The flight: the loop and its stages, metrics, the result, the mission planner, the world grid.
uavsim_room(uavsim_sim)
target_link_libraries(uavsim_sim
  PUBLIC uavsim_mapping uavsim_sampling uavsim_clearance uavsim_scenario uavsim_physics uavsim_sensors uavsim_planning
         uavsim_control Eigen3::Eigen)

add_subdirectory(report)
add_subdirectory(batch)
add_subdirectory(tune)
