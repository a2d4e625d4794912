# The model's plain types (the world, the mission and its sorties, dynamic obstacles), header-only:
# they include only core/, the standard library and Eigen, so a room that reads them needs none
# of the loader.
add_library(uavsim_model INTERFACE)
target_include_directories(uavsim_model INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(uavsim_model INTERFACE Eigen3::Eigen)
