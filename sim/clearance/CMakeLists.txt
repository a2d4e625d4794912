# Exact clearance and collisions (FCL), moving obstacles and their clearance.
uavsim_room(uavsim_clearance)
target_link_libraries(uavsim_clearance PUBLIC uavsim_scenario uavsim_base Eigen3::Eigen
  PRIVATE fcl ccd)
