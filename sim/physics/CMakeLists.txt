# The vehicle and its air: Bullet rigid body, motors, ground effect, wind and Dryden turbulence;
# the range sensor's ray casting (Embree).
uavsim_room(uavsim_physics)
target_link_libraries(uavsim_physics PUBLIC uavsim_base Eigen3::Eigen PRIVATE PkgConfig::BULLET embree)
