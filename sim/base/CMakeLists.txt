# The ground of sim/: the seeded random streams every random source draws from, and the step
# stopwatch. Standard library only.
uavsim_room(uavsim_base)
