# The ground of sim/: the seeded random streams every random source draws from, the step
# stopwatch and the validation family (require.h). The standard library and Eigen only.
uavsim_room(uavsim_base)
target_link_libraries(uavsim_base PUBLIC Eigen3::Eigen)
