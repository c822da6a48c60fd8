# The soccer server: a library (physics, referee, protocol, scenarios, log,
# UDP server) and thin mains.
add_library(icp_sim
  src/motion_model.cpp
  src/player_actions.cpp
  src/world.cpp
  src/world_check.cpp
  src/field_areas.cpp
  src/offside_rule.cpp
  src/back_pass_rule.cpp
  src/free_kick_rule.cpp
  src/foul_rule.cpp
  src/referee.cpp
  src/scenario.cpp
  src/scenario_judge.cpp
  src/bot.cpp
  src/game.cpp
  src/messages.cpp
  src/see_message.cpp
  src/game_log.cpp
  src/server.cpp
)
target_include_directories(icp_sim PUBLIC include)
target_link_libraries(icp_sim PUBLIC icp_protocol Eigen3::Eigen box2d::box2d
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

add_executable(icp_server app/icp_server.cpp)
target_link_libraries(icp_server PRIVATE icp_sim CLI11::CLI11)

add_executable(icp_trainer app/icp_trainer.cpp)
target_link_libraries(icp_trainer PRIVATE icp_sim CLI11::CLI11)

add_executable(icp_fill_slots app/icp_fill_slots.cpp)
target_link_libraries(icp_fill_slots PRIVATE icp_protocol CLI11::CLI11)

add_executable(icp_sim_bench app/icp_sim_bench.cpp)
target_link_libraries(icp_sim_bench PRIVATE icp_sim CLI11::CLI11 Threads::Threads)
target_compile_definitions(icp_sim_bench PRIVATE
  ICP_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

add_executable(icp_sim_tests
  tests/motion_model_test.cpp
  tests/physics_test.cpp
  tests/referee_test.cpp
  tests/messages_test.cpp
  tests/scenario_test.cpp
  tests/udp_sync_test.cpp
  tests/command_bounds_test.cpp
  tests/datagram_size_test.cpp
  tests/stray_datagram_test.cpp
  tests/dead_client_test.cpp
  tests/see_test.cpp
  tests/rcssserver_replies_test.cpp
  tests/offside_test.cpp
  tests/catch_rules_test.cpp
  tests/free_kick_fault_test.cpp
  tests/foul_test.cpp
  tests/scenario_judge_test.cpp
)
target_link_libraries(icp_sim_tests PRIVATE icp_sim GTest::gtest_main Threads::Threads)
target_compile_definitions(icp_sim_tests PRIVATE
  ICP_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  ICP_PROTOCOL_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/protocol/tests/golden")
gtest_discover_tests(icp_sim_tests)


# The libFuzzer harness of the scenario loader (configure with clang and
# -DICP_FUZZ=ON); tests/sim/test_fuzz_scenario.sh builds it without CMake.
if(ICP_FUZZ_TARGETS)
  set(proto ${PROJECT_SOURCE_DIR}/protocol/src)
  icp_add_fuzz_target(icp_sim_fuzz_scenario tests/fuzz_scenario.cpp src/scenario.cpp
    ${proto}/param_table.cpp ${proto}/play_mode.cpp ${proto}/sexp.cpp ${proto}/number_format.cpp)
  target_include_directories(icp_sim_fuzz_scenario PRIVATE include
    ${PROJECT_SOURCE_DIR}/protocol/include)
  target_link_libraries(icp_sim_fuzz_scenario PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
endif()
