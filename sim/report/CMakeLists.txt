# What a run or a batch writes: summary.json, CSV files, HTML reports and their SVG plots.
uavsim_room(uavsim_report)
# Boost.Math (header-only, Debian's libboost-dev): the normal distribution of the rank tests.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(uavsim_report PUBLIC uavsim_sim nlohmann_json::nlohmann_json
  PRIVATE Boost::headers)
# The version and git commit of the build (written at every build, see the top-level CMakeLists).
target_sources(uavsim_report PRIVATE ${UAVSIM_VERSION_SOURCE})
add_dependencies(uavsim_report uavsim_version_source)
