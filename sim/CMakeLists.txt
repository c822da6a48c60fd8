# The soccer server: a library (physics, referee, protocol, scenarios, log,
# UDP server) and thin mains.
add_library(icp_sim_protocol
  src/sexp.cpp
  src/command_parser.cpp
  src/play_mode.cpp
)
target_include_directories(icp_sim_protocol PUBLIC include)

add_library(icp_sim
  src/motion_model.cpp
  src/player_actions.cpp
  src/param_table.cpp
  src/world.cpp
  src/referee.cpp
  src/scenario.cpp
  src/bot.cpp
  src/game.cpp
  src/messages.cpp
  src/see_message.cpp
  src/game_log.cpp
  src/udp_socket.cpp
  src/server.cpp
)
target_include_directories(icp_sim PUBLIC include)
target_link_libraries(icp_sim PUBLIC icp_sim_protocol Eigen3::Eigen box2d::box2d
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

add_executable(icp_server app/icp_server.cpp)
target_link_libraries(icp_server PRIVATE icp_sim CLI11::CLI11)

add_executable(icp_sim_bench app/icp_sim_bench.cpp)
target_link_libraries(icp_sim_bench PRIVATE icp_sim CLI11::CLI11 Threads::Threads)
target_compile_definitions(icp_sim_bench PRIVATE
  ICP_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

add_executable(icp_sim_tests
  tests/motion_model_test.cpp
  tests/physics_test.cpp
  tests/referee_test.cpp
  tests/protocol_test.cpp
  tests/scenario_test.cpp
  tests/udp_sync_test.cpp
  tests/see_test.cpp
)
target_link_libraries(icp_sim_tests PRIVATE icp_sim GTest::gtest_main Threads::Threads)
target_compile_definitions(icp_sim_tests PRIVATE
  ICP_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
gtest_discover_tests(icp_sim_tests)

# The libFuzzer harness as a CMake target (configure with clang and
# -DICP_FUZZ=ON); tests/sim/test_fuzz_command_parser.sh builds it without CMake.
if(ICP_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(icp_sim_fuzz_command_parser
      tests/fuzz_command_parser.cpp src/sexp.cpp src/command_parser.cpp src/play_mode.cpp)
    target_include_directories(icp_sim_fuzz_command_parser PRIVATE include)
    target_compile_options(icp_sim_fuzz_command_parser PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(icp_sim_fuzz_command_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    message(WARNING "ICP_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++); sim fuzz target skipped")
  endif()
endif()
