find_package(GTest REQUIRED)
include(GoogleTest)

roost_test_suite(sexp LIBS roost_sexp)
roost_test_suite(net LIBS roost_net)
roost_test_suite(xml LIBS roost_xml)
roost_test_suite(robot LIBS roost_robot)
roost_test_suite(protocol LIBS roost_protocol)
roost_test_suite(world LIBS roost_world)
roost_test_suite(motion LIBS roost_motion)
roost_test_suite(behavior LIBS roost_behavior)
roost_test_suite(skills LIBS roost_skills)
roost_test_suite(strategy LIBS roost_strategy)
roost_test_suite(agent LIBS roost_agent)
roost_test_suite(sim LIBS roost_sim)
roost_test_suite(server LIBS roost_server nlohmann_json::nlohmann_json)
roost_test_suite(train LIBS roost_train)
# The trainer's end-to-end runs (in-process and under mpirun -np 2) find the binary and mpirun here.
if(TARGET roost-train)
  roost_test_suite(train_integration LABELS integration LIBS roost_train)
  if(TARGET test_train_integration)
    target_compile_definitions(test_train_integration PRIVATE ROOST_TRAIN_BIN="$<TARGET_FILE:roost-train>"
                                                              ROOST_MPIEXEC="${ROOST_MPIEXEC}")
    add_dependencies(test_train_integration roost-train)
  endif()
endif()
roost_test_suite(view LIBS roost_view)
# The viewer page in headless Chromium, driven by node (label browser); exit 77 = skipped, with the reason.
if(TARGET roost-view)
  find_program(ROOST_NODE node)
  if(ROOST_NODE)
    add_test(NAME view_browser COMMAND ${ROOST_NODE} ${CMAKE_SOURCE_DIR}/test/view/browser/view.test.mjs)
  else()
    add_test(NAME view_browser COMMAND sh -c "echo 'view_browser: SKIPPED: node is not installed'; exit 77")
  endif()
  set_tests_properties(view_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 900 ENVIRONMENT
    "ROOST_VIEW_BIN=$<TARGET_FILE:roost-view>;ROOST_VIEW_ARTEFACTS=${CMAKE_BINARY_DIR}/view-artefacts")
endif()

# Integration tests start the real binaries on loopback; they find them through these definitions.
if(TARGET roost-server AND TARGET roost-agent)
  roost_test_suite(integration LABELS integration LIBS roost_net roost_protocol roost_motion roost_sim nlohmann_json::nlohmann_json)
  if(TARGET test_integration)
    target_compile_definitions(test_integration PRIVATE ROOST_SERVER_BIN="$<TARGET_FILE:roost-server>"
                                                        ROOST_AGENT_BIN="$<TARGET_FILE:roost-agent>")
    add_dependencies(test_integration roost-server roost-agent)
  endif()
endif()

if(ROOST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)

# scripts/match's summary of a game log (python3, which the script needs anyway), on a constructed log.
add_test(NAME match_summary COMMAND bash ${CMAKE_SOURCE_DIR}/test/scripts/match_summary_test.sh)
set_tests_properties(match_summary PROPERTIES LABELS unit TIMEOUT 60)
