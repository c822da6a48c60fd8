# The rcssserver protocol, shared by the server (sim/) and the basic agent
# (agent_cpp/): S-expressions, commands, parameters, play modes, UDP.
add_library(icp_protocol STATIC
  src/sexp.cpp
  src/number_format.cpp
  src/play_mode.cpp
  src/param_table.cpp
  src/param_messages.cpp
  src/rcssserver_param_lists.cpp
  src/command_parser.cpp
  src/command_printer.cpp
  src/command_limits.cpp
  src/ignored_command_reply.cpp
  src/server_message_parser.cpp
  src/server_message_printer.cpp
  src/observation_parser.cpp
  src/udp_socket.cpp
  src/udp_client.cpp
)
target_include_directories(icp_protocol PUBLIC include)
target_link_libraries(icp_protocol PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)

add_executable(icp_protocol_tests
  tests/sexp_test.cpp
  tests/player_command_test.cpp
  tests/trainer_command_test.cpp
  tests/command_limits_test.cpp
  tests/server_message_test.cpp
  tests/params_test.cpp
  tests/play_mode_test.cpp
  tests/udp_test.cpp
)
target_link_libraries(icp_protocol_tests PRIVATE icp_protocol GTest::gtest_main)
target_compile_definitions(icp_protocol_tests PRIVATE
  ICP_PROTOCOL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(icp_protocol_tests)

# The libFuzzer harness as a CMake target (configure with clang and
# -DICP_FUZZ=ON); tests/protocol/test_fuzz_command_parser.sh builds it
# without CMake.
if(ICP_FUZZ_TARGETS)
  icp_add_fuzz_target(icp_protocol_fuzz_command_parser tests/fuzz_command_parser.cpp
    src/sexp.cpp src/number_format.cpp src/play_mode.cpp src/command_parser.cpp
    src/command_printer.cpp src/command_limits.cpp)
  target_include_directories(icp_protocol_fuzz_command_parser PRIVATE include)
  # The body's reader of server messages, with the basic agent's world model;
  # tests/protocol/test_fuzz_server_message.sh builds it without CMake.
  icp_add_fuzz_target(icp_protocol_fuzz_server_message tests/fuzz_server_message.cpp
    src/sexp.cpp src/number_format.cpp src/play_mode.cpp src/param_table.cpp
    src/server_message_parser.cpp src/server_message_printer.cpp src/observation_parser.cpp
    ${PROJECT_SOURCE_DIR}/agent_cpp/src/world_model.cpp)
  target_include_directories(icp_protocol_fuzz_server_message PRIVATE include
    ${PROJECT_SOURCE_DIR}/agent_cpp/include)
  target_link_libraries(icp_protocol_fuzz_server_message PRIVATE Eigen3::Eigen fmt::fmt)
endif()
