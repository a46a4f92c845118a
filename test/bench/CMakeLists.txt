# Each test/bench/bench_NAME.cpp is one Google Benchmark program, linked against every Roost library.
# A short smoke run of each is registered with CTest (label "bench") so that a benchmark that breaks is
# noticed; the figures themselves come from the commands in docs/performance.md, never from a test.
find_package(benchmark REQUIRED)
pkg_check_modules(SFSEXP IMPORTED_TARGET sfsexp)

set(all_roost_libs "")
foreach(lib roost_sexp roost_net roost_robot roost_protocol roost_world roost_motion roost_behavior
            roost_skills roost_strategy roost_agent roost_sim roost_server roost_train)
  if(TARGET ${lib})
    list(APPEND all_roost_libs ${lib})
  endif()
endforeach()

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${all_roost_libs} benchmark::benchmark roost_options)
  if(TARGET PkgConfig::SFSEXP)
    target_link_libraries(${name} PRIVATE PkgConfig::SFSEXP)
    target_compile_definitions(${name} PRIVATE ROOST_HAVE_SFSEXP=1)
  endif()
  target_compile_definitions(${name} PRIVATE ROOST_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/test/data"
                                             ROOST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(TARGET roost-server)
    target_compile_definitions(${name} PRIVATE ROOST_SERVER_BIN="$<TARGET_FILE:roost-server>")
  endif()
  if(TARGET roost-agent)
    target_compile_definitions(${name} PRIVATE ROOST_AGENT_BIN="$<TARGET_FILE:roost-agent>")
  endif()
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(${name}_smoke PROPERTIES LABELS bench TIMEOUT 300)
endforeach()
# The 22-agent match benchmark's smoke run measures 2 simulated s a case instead of 20 (138 s on the quiet
# machine, 250-300 s beside other matches).
if(TARGET bench_server)
  set_tests_properties(bench_server_smoke PROPERTIES ENVIRONMENT ROOST_BENCH_MATCH_SECONDS=2)
endif()
