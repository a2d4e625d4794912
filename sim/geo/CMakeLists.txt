# Worlds from geodata: OpenStreetMap extracts (libosmium), the local metric frame (PROJ), terrain
# from a DEM (GDAL), footprints made valid solids (GEOS). These libraries are used here and
# nowhere else; only the import-osm command links this room.
find_path(OSMIUM_INCLUDE_DIR osmium/version.hpp REQUIRED)  # libosmium2-dev, header-only
find_package(PROJ 9 CONFIG REQUIRED)
find_package(GDAL 3.6 CONFIG REQUIRED)
find_package(GEOS 3.10 CONFIG REQUIRED)  # ConstrainedDelaunayTriangulation since 3.10
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(EXPAT REQUIRED)
uavsim_room(uavsim_geo)
target_include_directories(uavsim_geo SYSTEM PRIVATE ${OSMIUM_INCLUDE_DIR})
# What the room's objects call; the import-osm module (apps/import_osm/) links them too.
add_library(uavsim_geodata INTERFACE)
target_link_libraries(uavsim_geodata INTERFACE PROJ::proj GDAL::GDAL GEOS::geos_c ZLIB::ZLIB
                      BZip2::BZip2 EXPAT::EXPAT Threads::Threads)
target_link_libraries(uavsim_geo PUBLIC uavsim_scenario Eigen3::Eigen PRIVATE uavsim_geodata)
set_target_properties(uavsim_geo PROPERTIES POSITION_INDEPENDENT_CODE ON)  # in that module
