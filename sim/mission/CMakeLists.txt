# The mission against its world: its geometry (start, goal, approach, inspection pass), the
# world's planning grid, and the planning of the reference the flight tracks.
uavsim_room(uavsim_mission)
target_link_libraries(uavsim_mission
  PUBLIC uavsim_world uavsim_sampling uavsim_clearance uavsim_scenario uavsim_planning Eigen3::Eigen)
