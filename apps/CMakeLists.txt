file(GLOB UAVSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(uavsim ${UAVSIM_APP_SOURCES})
target_link_libraries(uavsim PRIVATE uavsim_tune uavsim_batch nlohmann_json::nlohmann_json CLI11::CLI11 ${CMAKE_DL_LIBS})
add_subdirectory(import_osm)  # the module of `uavsim import-osm`, with the geodata libraries

# The Python module, when pybind11 and Python's headers are there (Debian: pybind11-dev,
# python3-dev). Debian's interpreter, whose numpy, pandas and pytest the package list installs.
if(UAVSIM_BUILD_PYTHON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)
  if(pybind11_FOUND AND Python_FOUND)
    set(UAVSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The module's interpreter")
    add_subdirectory(python)
  else()
    message(STATUS "uavsim: no pybind11 or Python headers; the Python module is not built")
  endif()
endif()
