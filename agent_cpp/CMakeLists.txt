# The basic agent: a library (blackboard, world model, abilities; the
# protocol is the shared library in protocol/),
# the SWI-Prolog foreign library over the blackboard, and thin executables.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWIPL REQUIRED IMPORTED_TARGET swipl)

set(ICP_BLACKBOARD_SOURCES
  src/blackboard/futex.cpp
  src/blackboard/shm_segment.cpp
  src/blackboard/robust_mutex.cpp
  src/blackboard/layout.cpp
  src/blackboard/header_check.cpp
  src/blackboard/body_blackboard.cpp
  src/blackboard/body_integrity.cpp
  src/blackboard/controller_blackboard.cpp
)

add_library(icp_blackboard_core STATIC ${ICP_BLACKBOARD_SOURCES})
target_include_directories(icp_blackboard_core PUBLIC include)
target_link_libraries(icp_blackboard_core PUBLIC Threads::Threads rt icp_protocol)   # ServerParams: the models' parameters

add_library(icp_agent_core STATIC
  src/body_command.cpp
  src/world_model.cpp
  src/motion.cpp
  src/abilities/fine.cpp
  src/abilities/medium.cpp
  src/abilities/ball_sender.cpp
  src/abilities/coarse.cpp
  src/abilities/strategic.cpp
  src/formation.cpp
  src/formation_play.cpp
  src/ability_table.cpp
  src/ability_factory.cpp
  src/log.cpp
  src/basic_agent.cpp
)
target_include_directories(icp_agent_core PUBLIC include)
target_link_libraries(icp_agent_core PUBLIC icp_protocol icp_blackboard_core Eigen3::Eigen fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json)

add_executable(icp_agent app/main.cpp)
target_link_libraries(icp_agent PRIVATE icp_agent_core CLI11::CLI11)

# The foreign library: loaded into swipl, which provides the PL_* symbols.
# It compiles the blackboard sources itself, never sanitized: an ASan
# runtime cannot be loaded into an uninstrumented swipl.
add_library(icp_blackboard SHARED
  prolog/icp_blackboard.cpp
  ${ICP_BLACKBOARD_SOURCES}
)
target_include_directories(icp_blackboard PRIVATE include ${SWIPL_INCLUDE_DIRS}
  $<TARGET_PROPERTY:icp_protocol,INTERFACE_INCLUDE_DIRECTORIES>)   # header only: ServerParams
target_link_libraries(icp_blackboard PRIVATE Threads::Threads rt)
set_target_properties(icp_blackboard PROPERTIES PREFIX "lib" OUTPUT_NAME icp_blackboard)
if(ICP_SANITIZE)
  target_compile_options(icp_blackboard PRIVATE -fno-sanitize=all)
  target_link_options(icp_blackboard PRIVATE -fno-sanitize=all)
endif()

# A blackboard peer for tests and the round-trip benchmark: answers every
# command with started/done events and publishes a synthetic world.
add_executable(icp_bb_echo app/bb_echo.cpp)
target_link_libraries(icp_bb_echo PRIVATE icp_agent_core CLI11::CLI11)

add_executable(icp_blackboard_tests
  tests/blackboard_test.cpp
)
target_link_libraries(icp_blackboard_tests PRIVATE icp_blackboard_core GTest::gtest_main)
gtest_discover_tests(icp_blackboard_tests)

add_executable(icp_agent_tests
  tests/world_model_test.cpp
  tests/abilities_test.cpp
  tests/lockstep_test.cpp
  tests/corrupt_blackboard_test.cpp
  tests/fullstate_required_test.cpp
  tests/formation_test.cpp
  tests/strategic_test.cpp
)
target_link_libraries(icp_agent_tests PRIVATE icp_agent_core GTest::gtest_main Threads::Threads
  nlohmann_json::nlohmann_json)
target_compile_definitions(icp_agent_tests PRIVATE
  ICP_FORMATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/formations")
gtest_discover_tests(icp_agent_tests)

# Abilities in the project's soccer server (started as a child process).
if(TARGET icp_server)
  add_executable(icp_agent_server_tests tests/server_test.cpp)
  target_link_libraries(icp_agent_server_tests PRIVATE icp_agent_core GTest::gtest_main Threads::Threads)
  target_compile_definitions(icp_agent_server_tests PRIVATE
    ICP_SERVER_EXE="$<TARGET_FILE:icp_server>"
    ICP_AGENT_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/scenarios"
    ICP_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios")
  add_dependencies(icp_agent_server_tests icp_server)
  gtest_discover_tests(icp_agent_server_tests PROPERTIES TIMEOUT 60)
endif()

# Benchmark (not a test): see agent_cpp/bench/run_blackboard_bench.sh.
add_executable(icp_bb_bench bench/bb_bench.cpp)
target_link_libraries(icp_bb_bench PRIVATE icp_blackboard_core CLI11::CLI11)
