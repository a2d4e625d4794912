# The simulator: adapts the outside world (YAML, meshes, Bullet, FCL) to planning and control.
# Rooms, each its own library; a room includes only rooms listed before it:
#   model < base < sensors < physics < scenario < clearance < sampling < mapping < world < mission < flight
#   < report < batch < tune < geo.
function(uavsim_room target)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  uavsim_precompile(${target})
endfunction()

add_subdirectory(model)
add_subdirectory(base)
add_subdirectory(sensors)
add_subdirectory(physics)
add_subdirectory(scenario)
add_subdirectory(clearance)
add_subdirectory(sampling)
add_subdirectory(mapping)

add_subdirectory(world)
add_subdirectory(mission)
add_subdirectory(flight)
# uavsim::sim, what an importer links for flights: the flight room and every room below it.
add_library(uavsim_sim INTERFACE)
target_link_libraries(uavsim_sim INTERFACE uavsim_flight)

add_subdirectory(report)
add_subdirectory(batch)
add_subdirectory(tune)
add_subdirectory(geo)
