# The agent's planning: maps, policies, navigation, the executive. Links no simulator.
add_library(seekbench_planning occupancy_grid.cc path_planner.cc path_follower.cc
            search_policy.cc world_model.cc task_planner.cc scan_matcher.cc grasp_planner.cc grasp_synthesis.cc
            ompl_planner.cc arm_collision.cc arm_planner.cc frontier.cc table_views.cc privileged.cc
            # The agent: knowledge, updaters, behaviours, the executive, and their wiring.
            agent_event.cc knowledge.cc updaters.cc updater_tables.cc request.cc behaviour.cc
            behaviour_navigate.cc behaviour_inspect.cc behaviour_grasp.cc behaviour_explore.cc behaviour_ask_policy.cc
            executive.cc agent.cc)
add_library(seekbench::planning ALIAS seekbench_planning)
target_link_libraries(seekbench_planning PUBLIC seekbench::core seekbench::robots seekbench::perception)
# OMPL stays out of planning's headers (ompl_planner.h has none of it).
target_include_directories(seekbench_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(seekbench_planning PRIVATE ${OMPL_LIBRARIES})
# FCL (over octomap's OcTree) checks the arm's motion; both stay out of planning's headers.
target_link_libraries(seekbench_planning PRIVATE fcl ${OCTOMAP_LIBRARIES})

add_executable(planning_test test/path_planner_test.cc test/search_policy_test.cc
               test/path_follower_test.cc test/agent_test.cc test/task_planner_test.cc
               test/scan_matcher_test.cc test/navigation_test.cc test/grasp_planner_test.cc test/grasp_synthesis_test.cc
               test/ompl_planner_test.cc test/arm_planner_test.cc test/frontier_test.cc
               test/behaviour_test.cc test/executive_test.cc)
target_link_libraries(planning_test PRIVATE seekbench::planning GTest::gtest_main)
target_compile_definitions(planning_test PRIVATE
  SEEKBENCH_TEST_WORD_VECTORS="${SEEKBENCH_UNIT_WORD_VECTORS}")
gtest_discover_tests(planning_test PROPERTIES LABELS unit)
