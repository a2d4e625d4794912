# The online map: an OctoMap octree fed by the range sensor, seen by planners as a MapView.
uavsim_room(uavsim_mapping)
target_link_libraries(uavsim_mapping PUBLIC uavsim_planning Eigen3::Eigen PRIVATE octomap octomath)
