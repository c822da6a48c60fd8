# The soccer server: a library (physics, referee, protocol) and a thin main.
add_library(icp_sim
  src/motion_model.cpp
)
target_include_directories(icp_sim PUBLIC include)
target_link_libraries(icp_sim PUBLIC Eigen3::Eigen box2d::box2d)

add_executable(icp_sim_tests
  tests/motion_model_test.cpp
)
target_link_libraries(icp_sim_tests PRIVATE icp_sim GTest::gtest_main)
gtest_discover_tests(icp_sim_tests)
