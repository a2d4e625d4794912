# Debian packages of the two install components (cmake/install.cmake), for Debian 12:
#   cpack -G DEB --config build/release/CPackConfig.cmake   ->   uavsim_VERSION_amd64.deb and
#   uavsim-dev_VERSION_amd64.deb;   apt-get install ./uavsim_*.deb ./uavsim-dev_*.deb
# uavsim: the program, the Python module, the shipped scenarios and worlds; its library
# dependencies come from dpkg-shlibdeps. uavsim-dev: the static libraries, headers, CMake
# package and pkg-config files, depending on the -dev packages an importer's build needs.
# tests/package/ checks both (contents and dependencies; and, labelled package-root, an install
# into a clean Debian 12 root).
set(CPACK_PACKAGE_NAME uavsim)
set(CPACK_PACKAGE_VENDOR "the uavsim authors")
set(CPACK_PACKAGE_CONTACT "the uavsim authors <uavsim@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulation testbed for UAV obstacle avoidance")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)  # xz takes several times longer for the static libraries
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://uavsim.invalid")

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME uavsim)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# The module is built for Debian 12's Python 3.11 and hands out numpy arrays.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "python3-pandas")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
  "simulation testbed for UAV obstacle avoidance\n"
  "Flies a simulated quadcopter (Bullet rigid body, rotor dynamics, wind) along a planned\n"
  "reference with a cascaded PID, MPC or the studies' controllers, and reports tracking,\n"
  "clearance and collisions: the uavsim program, its Python module, and the shipped\n"
  "scenarios and worlds in /usr/share/uavsim.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME uavsim-dev)
# zlib1g-dev: assimp's CMake targets and clp.pc name libz.so itself, which libassimp-dev and
# coinor-libclp-dev do not pull in (found by the clean-root test); libutf8proc-dev: uavsimConfig
# finds libutf8proc.pc (the clean-root test again).
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "uavsim (= ${PROJECT_VERSION}), libeigen3-dev, libbullet-dev, libembree-dev, libfcl-dev, "
  "libccd-dev, libassimp-dev, libyaml-cpp-dev, nlohmann-json3-dev, libompl-dev, liboctomap-dev, "
  "libboost-dev, coinor-libclp-dev, libnlopt-cxx-dev, libmuparser-dev, libutf8proc-dev, zlib1g-dev, "
  "pkg-config")
set(CPACK_COMPONENT_DEV_DESCRIPTION
  "development files of uavsim's libraries\n"
  "The static libraries of uavsim's planning, control and simulation rooms with their headers\n"
  "(#include <uavsim/planning/astar.h>), the CMake package (find_package(uavsim CONFIG),\n"
  "uavsim:: targets) and pkg-config files (uavsim-planning, uavsim-control).")
string(REPLACE ";" "" CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${CPACK_DEBIAN_DEV_PACKAGE_DEPENDS}")
string(REPLACE ";" "" CPACK_COMPONENT_RUNTIME_DESCRIPTION "${CPACK_COMPONENT_RUNTIME_DESCRIPTION}")
string(REPLACE ";" "" CPACK_COMPONENT_DEV_DESCRIPTION "${CPACK_COMPONENT_DEV_DESCRIPTION}")
include(CPack)
