# The Python package `uavsim` (pybind11 from Debian: pybind11-dev, python3-dev): its C++ part
# `uavsim._core` and its Python files (uavsim/), assembled in build/<dir>/python/uavsim/
# (importable with PYTHONPATH=build/<dir>/python) and installed into the interpreter's
# site-packages folder under the prefix, with the gymnasium tasks' scenarios and worlds.
# NO_EXTRAS: no LTO (its serial link is slow and warns) and no stripping.
pybind11_add_module(uavsim_python NO_EXTRAS uavsim_module.cc array_ring.cc episode_choice.cc gil_release.cc
                    gym_episode.cc stepped_flight.cc thread_pool.cc tune_binding.cc)
set(UAVSIM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/uavsim)
set_target_properties(uavsim_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${UAVSIM_PYTHON_PACKAGE_DIR})
target_link_libraries(uavsim_python PRIVATE uavsim_tune uavsim_batch uavsim_report
                      nlohmann_json::nlohmann_json)

set(UAVSIM_PYTHON_SOURCES __init__.py gym.py _render.py _core.pyi py.typed)
foreach(file ${UAVSIM_PYTHON_SOURCES})
  configure_file(uavsim/${file} ${UAVSIM_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()
# The gymnasium tasks' scenarios (scenarios/gym_*.yaml) and their worlds: the build tree's
# package reads them from the source tree, the installed one from share/uavsim
# (cmake/install.cmake installs every scenario and world there).
set(UAVSIM_DATA_DIR ${PROJECT_SOURCE_DIR})
configure_file(uavsim/_data.py.in ${UAVSIM_PYTHON_PACKAGE_DIR}/_data.py @ONLY)

# Where the interpreter finds packages under the prefix, from its sysconfig: the site-packages
# folder on its sys.path below CMAKE_INSTALL_PREFIX (Debian's /usr/local/lib/python3.X/
# dist-packages for /usr/local), else its posix_prefix scheme's (lib/python3.X/site-packages).
execute_process(
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/site_packages_dir.py
          ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE site_result)
if(NOT site_result EQUAL 0 OR site_dir STREQUAL "")
  message(FATAL_ERROR "uavsim: ${Python_EXECUTABLE} did not name its site-packages folder")
endif()
set(UAVSIM_PYTHON_SITE_DIR "${site_dir}" CACHE STRING
    "Where the Python package is installed, relative to the prefix (from the interpreter)")
set(UAVSIM_PYTHON_INSTALL_DIR ${UAVSIM_PYTHON_SITE_DIR})
install(TARGETS uavsim_python LIBRARY DESTINATION ${UAVSIM_PYTHON_INSTALL_DIR}/uavsim
        COMPONENT runtime)
foreach(file ${UAVSIM_PYTHON_SOURCES})
  install(FILES uavsim/${file} DESTINATION ${UAVSIM_PYTHON_INSTALL_DIR}/uavsim COMPONENT runtime)
endforeach()
# The installed package finds its data relative to itself: share/uavsim under the prefix.
include(GNUInstallDirs)
file(RELATIVE_PATH UAVSIM_DATA_DIR_FROM_PACKAGE
     /prefix/${UAVSIM_PYTHON_INSTALL_DIR}/uavsim /prefix/${CMAKE_INSTALL_DATADIR}/uavsim)
set(UAVSIM_DATA_DIR "package:${UAVSIM_DATA_DIR_FROM_PACKAGE}")
configure_file(uavsim/_data.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_data.py @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/_data.py
        DESTINATION ${UAVSIM_PYTHON_INSTALL_DIR}/uavsim COMPONENT runtime)
