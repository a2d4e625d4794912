# The flight: the loop and its stages, its metrics and its result.
uavsim_room(uavsim_flight)
target_link_libraries(uavsim_flight
  PUBLIC uavsim_mission uavsim_world uavsim_mapping uavsim_clearance uavsim_scenario
         uavsim_physics uavsim_sensors uavsim_planning uavsim_control Eigen3::Eigen)
