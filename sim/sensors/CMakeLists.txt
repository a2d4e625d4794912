# Sensor models (IMU, GPS, obstacle sensor) and the seeded noise streams every random source draws from.
uavsim_room(uavsim_sensors)
target_link_libraries(uavsim_sensors PUBLIC uavsim_control Eigen3::Eigen)
