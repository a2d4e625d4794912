# Installation, in two components: `runtime` (the uavsim binary, import-osm's module in
# lib/uavsim/, the Python module, the shipped scenarios, worlds and meshes under share/uavsim/,
# the licence and docs under share/doc/uavsim/)
# and `dev` (the libraries of control/, planning/ and sim/'s rooms, their headers as
# <uavsim/...>, the exported targets uavsim:: with uavsimConfig.cmake and its version file, and
# uavsim-planning.pc, uavsim-control.pc). cmake/package.cmake makes a Debian package of each.
include(CMakePackageConfigHelpers)

set(UAVSIM_LIBRARIES uavsim_control uavsim_planning uavsim_model uavsim_base uavsim_sensors uavsim_physics
    uavsim_scenario uavsim_clearance uavsim_sampling uavsim_mapping uavsim_world uavsim_mission
    uavsim_flight uavsim_sim uavsim_report
    uavsim_batch uavsim_tune)

# The headers as a user includes them: <uavsim/planning/astar.h>. The tree's own sources include
# "planning/astar.h" from the source root; the copies in build/include/uavsim/ have those includes
# prefixed with uavsim/ (cmake/prefix_includes.cmake), so that an importer needs only include/ on
# its path, and no generic sim/, control/ or planning/ folder lands there.
file(GLOB_RECURSE UAVSIM_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/control/*.h ${PROJECT_SOURCE_DIR}/planning/*.h
     ${PROJECT_SOURCE_DIR}/sim/*.h)
set(UAVSIM_PREFIXED_HEADERS "")
set(UAVSIM_HEADER_SOURCES "")
foreach(h ${UAVSIM_HEADERS})
  list(APPEND UAVSIM_PREFIXED_HEADERS ${PROJECT_BINARY_DIR}/include/uavsim/${h})
  list(APPEND UAVSIM_HEADER_SOURCES ${PROJECT_SOURCE_DIR}/${h})
endforeach()
add_custom_command(OUTPUT ${UAVSIM_PREFIXED_HEADERS}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT_DIR=${PROJECT_BINARY_DIR}/include/uavsim
          -P ${PROJECT_SOURCE_DIR}/cmake/prefix_includes.cmake
  DEPENDS ${UAVSIM_HEADER_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/prefix_includes.cmake
  COMMENT "Headers as <uavsim/...>" VERBATIM)
add_custom_target(uavsim_headers ALL DEPENDS ${UAVSIM_PREFIXED_HEADERS})

foreach(lib ${UAVSIM_LIBRARIES})
  # uavsim::planning for uavsim_planning, and so on.
  string(REGEX REPLACE "^uavsim_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(uavsim::${short} ALIAS ${lib})
  # <uavsim/...> for a project that adds this tree with add_subdirectory() too (uavsim_sim, an
  # interface library, has it from the flight room).
  get_target_property(type ${lib} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
    add_dependencies(${lib} uavsim_headers)
  endif()
endforeach()

install(TARGETS uavsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS ${UAVSIM_LIBRARIES} EXPORT uavsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_BINARY_DIR}/include/uavsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT dev)
install(EXPORT uavsimTargets NAMESPACE uavsim::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavsim COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/uavsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/uavsimConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/uavsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/uavsimConfig.cmake ${PROJECT_BINARY_DIR}/uavsimConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/uavsimOmpl.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavsim COMPONENT dev)
# pkg-config, one file per Eigen-only library: a planning-only user links no QP solver.
# uavsim.pc (both, deprecated) stays for those who used it.
foreach(pc uavsim-planning uavsim-control uavsim)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
          COMPONENT dev)
endforeach()

# The shipped data, beside each other as in the tree (scenarios name ../worlds/, worlds
# ../meshes/, and every file's yaml-language-server line ../docs/uavsim.schema.json).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/worlds
        ${PROJECT_SOURCE_DIR}/meshes DESTINATION ${CMAKE_INSTALL_DATADIR}/uavsim COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/docs/uavsim.schema.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/uavsim/docs COMPONENT runtime)
install(FILES LICENSE THIRD_PARTY.md CHANGELOG.md README.md CITATION.cff docs/format.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
