# Every *_bench.cc is one Google Benchmark program.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE uavsim_batch benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE
    UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" UAVSIM_SHARED_DIR="${UAVSIM_SHARED_DIR}"
    UAVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
# The memory benchmark runs the command line.
add_dependencies(memory_bench uavsim)
