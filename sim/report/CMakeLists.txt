# What a run or a batch writes: summary.json, CSV files, HTML reports and their SVG plots,
# scene.glb (assimp's glTF2 exporter, private to this room and sim/scenario/), and the
# report's 3D viewer (a committed bundle, see tools/viewer/README.md, compiled in as bytes).
uavsim_room(uavsim_report)
# Boost.Math (header-only, Debian's libboost-dev): the normal distribution of the rank tests.
find_package(Boost 1.74 REQUIRED)
# The 3D viewer's bundle (tools/viewer), compiled into the library.
set(viewer_bundle ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.min.js)
set(viewer_source ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle_data.cc)
add_custom_command(
  OUTPUT ${viewer_source}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${viewer_bundle} -DOUTPUT=${viewer_source}
          -P ${PROJECT_SOURCE_DIR}/tools/viewer/embed_file.cmake
  DEPENDS ${viewer_bundle} ${PROJECT_SOURCE_DIR}/tools/viewer/embed_file.cmake
  COMMENT "Embedding the 3D viewer bundle")
target_sources(uavsim_report PRIVATE ${viewer_source})
# assimp: the glTF 2 exporter of scene.glb.
target_link_libraries(uavsim_report PUBLIC uavsim_flight nlohmann_json::nlohmann_json
  PRIVATE Boost::headers assimp::assimp)
# The version and git commit of the build (written at every build, see the top-level CMakeLists).
target_sources(uavsim_report PRIVATE ${UAVSIM_VERSION_SOURCE})
add_dependencies(uavsim_report uavsim_version_source)
