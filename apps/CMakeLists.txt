file(GLOB UAVSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(uavsim ${UAVSIM_APP_SOURCES})
target_link_libraries(uavsim PRIVATE uavsim_batch nlohmann_json::nlohmann_json CLI11::CLI11)
