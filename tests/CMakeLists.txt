include(GoogleTest)

# One test executable per module folder; every *_test.cc in it is part of it.
function(uavsim_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    UAVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    UAVSIM_SHARED_DIR="${UAVSIM_SHARED_DIR}"
    UAVSIM_BINARY="$<TARGET_FILE:uavsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

uavsim_test_suite(control_tests control uavsim_control)
uavsim_test_suite(planning_tests planning uavsim_planning)
uavsim_test_suite(sim_tests sim uavsim_sim)
uavsim_test_suite(app_tests apps uavsim_sim)
if(TARGET app_tests)
  add_dependencies(app_tests uavsim)
endif()

# Reports in a real browser (headless Chromium); the tests skip when it is not installed.
find_package(ZLIB REQUIRED)
uavsim_test_suite(browser_tests browser uavsim_sim ZLIB::ZLIB)
if(TARGET browser_tests)
  add_dependencies(browser_tests uavsim)
endif()
