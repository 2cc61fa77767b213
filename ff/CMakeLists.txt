# The task planner: a library (no ROS), the `ff` command and the `ff_node` ROS node.
add_library(flextamp_ff STATIC
  src/sexpr.cpp src/parser.cpp src/grounding.cpp src/state.cpp src/heuristic.cpp src/search.cpp
  src/planner.cpp src/plan_improvement.cpp src/validator.cpp src/limits.cpp src/normal_form.cpp
  src/mutex.cpp)
target_include_directories(flextamp_ff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(flextamp_ff PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(ff_command ff_main.cpp)
set_target_properties(ff_command PROPERTIES OUTPUT_NAME ff)
target_link_libraries(ff_command flextamp_ff)
# Linked statically: on a task of a few milliseconds, loading and relocating libstdc++ was a
# quarter of the run (see docs/benchmarks.md, small tasks). The sanitizers' runtimes are shared.
if(NOT FLEXTAMP_SANITIZE)
  target_link_options(ff_command PRIVATE -static)
endif()

add_executable(ff_node ff_node.cpp)
target_include_directories(ff_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(ff_node flextamp_ff ${catkin_LIBRARIES})
add_dependencies(ff_node ${PROJECT_NAME}_generate_messages_cpp)

add_executable(ff_validate ff_validate_main.cpp)
target_link_libraries(ff_validate flextamp_ff)
if(NOT FLEXTAMP_SANITIZE)
  target_link_options(ff_validate PRIVATE -static)
endif()

install(TARGETS flextamp_ff ff_command ff_validate ff_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(ff_tests test/test_parser.cpp test/test_grounding.cpp test/test_search.cpp test/test_planner.cpp
                   test/test_command.cpp)
  target_include_directories(ff_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(ff_tests PRIVATE FLEXTAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FF_COMMAND="$<TARGET_FILE:ff_command>" FF_VALIDATE_COMMAND="$<TARGET_FILE:ff_validate>")
  add_dependencies(ff_tests ff_command ff_validate)
  target_link_libraries(ff_tests flextamp_ff gtest_main)
endif()
