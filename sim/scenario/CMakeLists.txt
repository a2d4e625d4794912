# Scenario and world types, their YAML loaders, meshes, voxel files, catenaries, load errors.
# yaml-cpp, assimp and utf8proc are used here and nowhere else.
uavsim_room(uavsim_scenario)
target_link_libraries(uavsim_scenario
  PUBLIC uavsim_model uavsim_physics uavsim_sensors uavsim_planning uavsim_control Eigen3::Eigen
  PRIVATE yaml-cpp assimp::assimp nlohmann_json::nlohmann_json PkgConfig::UTF8PROC)
