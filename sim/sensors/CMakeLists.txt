# Sensor models: IMU, GPS, the obstacle sensor, the range sensor's beams.
uavsim_room(uavsim_sensors)
target_link_libraries(uavsim_sensors PUBLIC uavsim_base uavsim_control Eigen3::Eigen)
