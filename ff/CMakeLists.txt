# The task planner: a library (no ROS), the `ff` command and the `ff_node` ROS node.
add_library(flextamp_ff STATIC
  src/sexpr.cpp src/parser.cpp src/grounding.cpp src/state.cpp src/heuristic.cpp src/search.cpp
  src/planner.cpp src/plan_improvement.cpp src/validator.cpp)
target_include_directories(flextamp_ff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(flextamp_ff PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(ff_command ff_main.cpp)
set_target_properties(ff_command PROPERTIES OUTPUT_NAME ff)
target_link_libraries(ff_command flextamp_ff)

add_executable(ff_validate ff_validate_main.cpp)
target_link_libraries(ff_validate flextamp_ff)

install(TARGETS flextamp_ff ff_command ff_validate
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
