#!/usr/bin/env bash
# The TIAGo kitchen demo end to end: starts a ROS master, ff_node and kautham_node, runs the TAMP
# client on instance 1 (or the configuration given as $1), draws the result (a PNG storyboard and an
# animated GIF) and prints where the task file and the pictures are.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$PWD/log/ros}" ROS_HOSTNAME=localhost ROS_MASTER_URI=http://localhost:11411
set +u; source install/setup.bash; set -u
config="${1:-demo/tiago_kitchen/configs/1_redcan_a_to_b.xml}"
out_dir="$PWD/log/demo"
mkdir -p "$out_dir"
task="$out_dir/$(basename "${config%.xml}")_task.xml"

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
roscore -p 11411 > "$out_dir/roscore.log" 2>&1 & pids+=($!)
until rosnode list > /dev/null 2>&1; do sleep 0.2; done
rosrun flextamp ff_node > "$out_dir/ff_node.log" 2>&1 & pids+=($!)
rosrun flextamp kautham_node _ik_link:=arm_tool_link _ik_time:=3 > "$out_dir/kautham_node.log" 2>&1 & pids+=($!)
echo "=== TAMP client on $config"
"$PWD/install/flextamp/lib/flextamp/tamp_client.py" "$config" --out "$task"
problem=$(/usr/bin/python3 -c "from flextamp.config import read_config; import sys; print(read_config(sys.argv[1]).kautham)" "$config")
"$PWD/install/flextamp/lib/flextamp/render_task.py" "$problem" "$task"
echo "=== demo done: task file $task, pictures beside it (server logs in $out_dir)"
