# `uavsim import-osm`'s work as a module the program loads for that command alone
# (apps/import_osm_command.cc), so that no other command loads the geodata libraries sim/geo
# links (GDAL and its hundred-odd libraries, PROJ, GEOS): about 60 ms at every start.
# The module holds this command and sim/geo's objects only; what else they call (the loaders,
# the mission room) binds at load time to the program's own code, which the program exports
# (ENABLE_EXPORTS; measured free at start). A module linking the static rooms itself would carry
# a second copy of each room's globals and code, one set used by the program and another by the
# module. A function the program does not link fails the load (RTLD_NOW), which the import-osm
# tests would show.
set_target_properties(uavsim PROPERTIES ENABLE_EXPORTS ON)
add_library(uavsim_import_osm MODULE import_osm.cc $<TARGET_OBJECTS:uavsim_geo>)
target_include_directories(uavsim_import_osm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_import_osm PRIVATE uavsim_geodata Eigen3::Eigen CLI11::CLI11)
# Where it lies from the program's folder: the same in the build tree and the install tree.
file(RELATIVE_PATH UAVSIM_MODULE_DIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/uavsim)
set_target_properties(uavsim_import_osm PROPERTIES PREFIX "" OUTPUT_NAME import_osm
                      LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:uavsim>/${UAVSIM_MODULE_DIR})
set_source_files_properties(../import_osm_command.cc DIRECTORY ..
                            PROPERTIES COMPILE_DEFINITIONS UAVSIM_MODULE_DIR="${UAVSIM_MODULE_DIR}")
add_dependencies(uavsim uavsim_import_osm)
install(TARGETS uavsim_import_osm LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/uavsim
        COMPONENT runtime)
