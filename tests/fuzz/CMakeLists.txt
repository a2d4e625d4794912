# libFuzzer harnesses of the loaders (clang; tools/fuzz.sh builds and runs them): in a build of
# their own (-DUAVSIM_FUZZ=ON: only the libraries the loaders need, instrumented for the fuzzer)
# or in a clang sanitizer build (-DUAVSIM_SANITIZE=ON), whose libraries carry edge counters.
if(UAVSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address)

  function(uavsim_room target)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  endfunction()

  add_subdirectory(${PROJECT_SOURCE_DIR}/control ${CMAKE_BINARY_DIR}/control)
  add_subdirectory(${PROJECT_SOURCE_DIR}/planning ${CMAKE_BINARY_DIR}/planning)
  add_subdirectory(${PROJECT_SOURCE_DIR}/sim/base ${CMAKE_BINARY_DIR}/sim/base)
  add_subdirectory(${PROJECT_SOURCE_DIR}/sim/sensors ${CMAKE_BINARY_DIR}/sim/sensors)
  add_subdirectory(${PROJECT_SOURCE_DIR}/sim/physics ${CMAKE_BINARY_DIR}/sim/physics)
  add_subdirectory(${PROJECT_SOURCE_DIR}/sim/scenario ${CMAKE_BINARY_DIR}/sim/scenario)
endif()

foreach(harness scenario world mesh voxel movingai)
  add_executable(${harness}_fuzz ${harness}_fuzz.cc)
  if(harness STREQUAL "movingai")
    target_link_libraries(${harness}_fuzz PRIVATE uavsim_planning)
  else()
    target_link_libraries(${harness}_fuzz PRIVATE uavsim_scenario)
  endif()
  target_compile_definitions(${harness}_fuzz PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${harness}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

# The batch folder's readers (runs.csv, manifest.json) need the batch room: the sanitizer build
# only (tools/fuzz.sh runs it when it is there).
if(TARGET uavsim_batch)
  add_executable(batch_folder_fuzz batch_folder_fuzz.cc)
  target_link_libraries(batch_folder_fuzz PRIVATE uavsim_batch)
  target_compile_definitions(batch_folder_fuzz PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(batch_folder_fuzz PRIVATE -fsanitize=fuzzer)
endif()
