# The Python module `uavsim` (pybind11 from Debian: pybind11-dev, python3-pybind11), built
# into build/<dir>/python/ (importable with PYTHONPATH there) and installed into the
# interpreter's site-packages path under the prefix.
# NO_EXTRAS: no LTO (its serial link is slow and warns) and no stripping.
pybind11_add_module(uavsim_python NO_EXTRAS uavsim_module.cc)
set_target_properties(uavsim_python PROPERTIES OUTPUT_NAME uavsim
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(uavsim_python PRIVATE uavsim_batch uavsim_report nlohmann_json::nlohmann_json)
# Debian's layout: lib/python3.X/dist-packages, on its interpreter's path under /usr (the
# Debian package) and under /usr/local alike (lib/python3/dist-packages is only under /usr).
set(UAVSIM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where the Python module is installed, relative to the prefix")
install(TARGETS uavsim_python LIBRARY DESTINATION ${UAVSIM_PYTHON_INSTALL_DIR} COMPONENT runtime)
