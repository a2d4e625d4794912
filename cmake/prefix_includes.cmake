# Writes the headers of control/, planning/ and sim/ under OUT_DIR (build/include/uavsim/) with
# their includes of the project's own headers prefixed by uavsim/: "planning/astar.h" becomes
# "uavsim/planning/astar.h". These copies are what is installed, so that an importer has only
# include/ on its path and writes #include <uavsim/planning/astar.h>.
# cmake -DSOURCE_DIR=... -DOUT_DIR=... -P prefix_includes.cmake
file(GLOB_RECURSE headers RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/control/*.h"
     "${SOURCE_DIR}/planning/*.h" "${SOURCE_DIR}/sim/*.h")
foreach(h IN LISTS headers)
  file(READ "${SOURCE_DIR}/${h}" text)
  string(REGEX REPLACE "#include \"(control|planning|sim)/" "#include \"uavsim/\\1/" text "${text}")
  set(out "${OUT_DIR}/${h}")
  if(EXISTS "${out}")
    file(READ "${out}" old)
    if(old STREQUAL text)
      file(TOUCH_NOCREATE "${out}")
      continue()
    endif()
  endif()
  file(WRITE "${out}" "${text}")
endforeach()
