# The motion planning core: Kautham problems, kinematics, controls, FCL geometry, OMPL planning.
# No ROS: the nodes and the console link it.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(Coin REQUIRED)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)  # urdfdom reports through it

add_library(kautham_core STATIC
  xml_input.cpp pose.cpp problem.cpp robot_model.cpp controls.cpp geometry.cpp parametrisation.cpp row_codec.cpp
  collision_world.cpp motion_bound.cpp scene.cpp motion_validator.cpp planner_registry.cpp planner.cpp ik.cpp grasp.cpp shapes.cpp session.cpp task_file.cpp benchmark.cpp controls_of.cpp)
target_include_directories(kautham_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(kautham_core SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(kautham_core PUBLIC ${OMPL_LIBRARIES} fcl assimp::assimp ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 Eigen3::Eigen Coin::Coin ${CONSOLE_BRIDGE_LIBRARY})
set_target_properties(kautham_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(kautham_core_tests test/test_problem_controls.cpp test/test_collision.cpp test/test_planning.cpp test/test_session.cpp test/test_task_file.cpp test/test_pose.cpp test/test_hostile_input.cpp test/test_fuzz_regressions.cpp test/test_real_material.cpp test/test_benchmark.cpp test/test_grasp.cpp test/test_robot_description.cpp test/test_shapes.cpp test/test_controls_of.cpp)
  target_compile_definitions(kautham_core_tests PRIVATE FLEXTAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEXTAMP_PYTHON="${PYTHON_EXECUTABLE}")
  target_link_libraries(kautham_core_tests kautham_core gtest_main)
endif()
