cmake_minimum_required(VERSION 3.10)
project(flextamp LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Our code builds without warnings; third-party headers come in as SYSTEM includes so theirs do not count.
option(FLEXTAMP_WERROR "Treat compiler warnings as errors" ON)
add_compile_options(-Wall -Wextra)
if(FLEXTAMP_WERROR)
  add_compile_options(-Werror)
endif()
# `make check-asan` and `make check-tsan` (scripts/check_sanitized.sh): the gtests under ASan and UBSan, or ThreadSanitizer.
option(FLEXTAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FLEXTAMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
option(FLEXTAMP_TSAN "Build with ThreadSanitizer" OFF)
if(FLEXTAMP_TSAN)
  add_compile_options(-fsanitize=thread -g1)
  add_link_options(-fsanitize=thread)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp roslib std_msgs geometry_msgs sensor_msgs visualization_msgs tf2_ros actionlib actionlib_msgs message_generation)
catkin_python_setup()

add_message_files(DIRECTORY msg FILES ActionSignature.msg fVector.msg robconf.msg)
file(GLOB FLEXTAMP_SRV_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/srv ${CMAKE_CURRENT_SOURCE_DIR}/srv/*.srv)
add_service_files(DIRECTORY srv FILES ${FLEXTAMP_SRV_FILES})
add_action_files(DIRECTORY action FILES PlanPath.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS roscpp roslib std_msgs geometry_msgs sensor_msgs visualization_msgs tf2_ros actionlib actionlib_msgs message_runtime)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

add_subdirectory(ff)
add_subdirectory(src/kautham_core)

add_executable(kautham_console src/console/kautham_console.cpp)
target_link_libraries(kautham_console kautham_core)
add_executable(kautham_bench src/console/kautham_bench.cpp)
target_link_libraries(kautham_bench kautham_core)
add_executable(kautham_snapshot src/console/kautham_snapshot.cpp)
target_link_libraries(kautham_snapshot kautham_core)
add_executable(kautham_node src/nodes/kautham_node.cpp src/nodes/scene_lease.cpp src/nodes/scene_publisher.cpp)
target_link_libraries(kautham_node kautham_core ${catkin_LIBRARIES})
add_dependencies(kautham_node ${PROJECT_NAME}_generate_messages_cpp)
install(TARGETS kautham_console kautham_bench kautham_snapshot kautham_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

catkin_install_python(PROGRAMS scripts/tamp_client.py scripts/render_task.py scripts/play_task.py scripts/rviz_snapshot.py
  scripts/bench_report.py scripts/tamp_bench.py scripts/controls_of.py
  test/ros/test_ff_node.py test/ros/test_kautham_node.py test/ros/test_tamp_demo.py test/ros/test_rviz.py
  test/ros/test_initial_tf.py test/ros/publish_frames.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/worker_env.sh DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)  # the env-loader of launch/tamp_workers.launch, found as $(find flextamp)/scripts
install(DIRECTORY demo launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY test/data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test)

# Runs a pytest folder as one catkin test whose junit result lands with the others.
function(flextamp_add_pytest name folder)
  catkin_run_tests_target(pytest ${name} pytest-${name}.xml
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${folder} --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${name}.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  flextamp_add_pytest(messages ${CMAKE_CURRENT_SOURCE_DIR}/test/python/messages)
  flextamp_add_pytest(client ${CMAKE_CURRENT_SOURCE_DIR}/test/python/client)
  flextamp_add_pytest(rviz ${CMAKE_CURRENT_SOURCE_DIR}/test/python/rviz)  # the installed rviz_snapshot.py
  flextamp_add_pytest(tools ${CMAKE_CURRENT_SOURCE_DIR}/test/python/tools)  # scripts/test_summary.py
  add_rostest(test/ff_node.test DEPENDENCIES ff_node ff_validate)
  add_rostest(test/kautham_node.test DEPENDENCIES kautham_node)
  add_rostest(test/tamp_demo.test DEPENDENCIES kautham_node ff_node)
  add_rostest(test/rviz.test DEPENDENCIES kautham_node)
  add_rostest(test/initial_tf.test DEPENDENCIES kautham_node ff_node)
endif()
