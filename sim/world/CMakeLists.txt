# The world handed to the simulators: its objects as Bullet bodies, its range-sensor scene
# (Embree), the meshes they share.
uavsim_room(uavsim_world)
target_link_libraries(uavsim_world PUBLIC uavsim_scenario uavsim_physics Eigen3::Eigen)
