# The OMPL planners over the world's exact geometry (OMPL only here; FCL through sim/clearance).
uavsim_room(uavsim_sampling)
# Only OMPL's own folder: its config also lists /usr/include, and -isystem /usr/include breaks
# libstdc++'s #include_next.
target_include_directories(uavsim_sampling SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(uavsim_sampling PUBLIC uavsim_clearance uavsim_scenario uavsim_planning
  Eigen3::Eigen PRIVATE uavsim::ompl)
