include(GoogleTest)

# One test executable per module folder; every *_test.cc in it is part of it.
function(uavsim_test_suite name folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UAVSIM_SHARED_DIR="${UAVSIM_SHARED_DIR}"
    UAVSIM_BINARY="$<TARGET_FILE:uavsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()

uavsim_test_suite(control_tests control control uavsim_control)
uavsim_test_suite(planning_tests planning planning uavsim_planning)
# sim/ mirrored: one suite per room, all labelled sim.
uavsim_test_suite(sim_sensors_tests sim/sensors sim uavsim_sensors)
uavsim_test_suite(sim_physics_tests sim/physics sim uavsim_physics)
uavsim_test_suite(sim_scenario_tests sim/scenario sim uavsim_scenario)
uavsim_test_suite(sim_clearance_tests sim/clearance sim uavsim_clearance)
uavsim_test_suite(sim_tests sim sim uavsim_sim)
uavsim_test_suite(sim_report_tests sim/report sim uavsim_report)
uavsim_test_suite(sim_batch_tests sim/batch sim uavsim_batch)
uavsim_test_suite(app_tests apps apps uavsim_batch)
if(TARGET app_tests)
  add_dependencies(app_tests uavsim)
endif()

# Reports in a real browser (headless Chromium); the tests skip when it is not installed.
find_package(ZLIB REQUIRED)
uavsim_test_suite(browser_tests browser browser uavsim_report ZLIB::ZLIB)
if(TARGET browser_tests)
  add_dependencies(browser_tests uavsim)
endif()

# sim/'s rooms include only the rooms below them (tools/check_rooms.py says which order).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME SimRooms.NoRoomIncludesARoomAboveIt
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_rooms.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(SimRooms.NoRoomIncludesARoomAboveIt PROPERTIES LABELS sim)
endif()

# A sharded batch on a real single-node Slurm cluster (Debian's slurm-wlm and munge,
# started in a temporary folder): tools/slurm/ as its README says. Skips (77) when not
# root or the packages are missing; under CI=true it fails instead.
add_test(NAME Slurm.ShardedBatchCancelResumeMerge
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/slurm_batch_test.sh
                 $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.ShardedBatchCancelResumeMerge PROPERTIES
  LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77)

# Hostile inputs through the built program, each under `ulimit -v 3000000` and a timeout:
# exit 2 with a located message, or, for valid heavy inputs, a finished run.
add_test(NAME hostile_inputs
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/hostile/hostile_inputs.sh
                 $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile_inputs PROPERTIES LABELS hostile TIMEOUT 180)
