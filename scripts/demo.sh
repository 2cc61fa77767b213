#!/usr/bin/env bash
# The TIAGo kitchen demo end to end: ff_node and kautham_node under names of their own, the TAMP
# client on instance 1 (or the configuration given as $1), then the result drawn (a PNG storyboard
# and an animated GIF); prints where the task file and the pictures are.
# The ROS master is the user's: the one at $ROS_MASTER_URI when it runs (nodes already there are
# left alone: ours have names of their own), else one started here at that URI's port
# (default http://localhost:11311), which must be on this machine.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$PWD/log/ros}" ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
[ -n "${ROS_IP:-}" ] || export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
set +u; source install/setup.bash; set -u
config="${1:-demo/tiago_kitchen/configs/1_redcan_a_to_b.xml}"
out_dir="$PWD/log/demo"
mkdir -p "$out_dir"
task="$out_dir/$(basename "${config%.xml}")_task.xml"

pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }  # SIGINT: the nodes unregister from the master
trap cleanup EXIT
master_online() { /usr/bin/python3 -c "import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)"; }
if master_online; then
  echo "=== using the ROS master at $ROS_MASTER_URI"
else
  read -r host port < <(/usr/bin/python3 -c "from urllib.parse import urlparse; import os; u = urlparse(os.environ['ROS_MASTER_URI']); print(u.hostname, u.port or 11311)")
  case "$host" in
    localhost|127.*|"$(hostname)"|"$(hostname -f 2>/dev/null)") ;;
    *) echo "demo.sh: no ROS master answers at ROS_MASTER_URI=$ROS_MASTER_URI, and $host is not this machine: start it there, or unset ROS_MASTER_URI" >&2
       exit 4 ;;
  esac
  echo "=== starting a ROS master at $ROS_MASTER_URI"
  roscore -p "$port" > "$out_dir/roscore.log" 2>&1 & pids+=($!)
  until master_online; do
    kill -0 "${pids[0]}" 2>/dev/null || { echo "demo.sh: roscore -p $port did not start (see $out_dir/roscore.log)" >&2; exit 4; }
    sleep 0.2
  done
fi
ff="/demo_ff_$$" motion="/demo_kautham_$$"
rosrun flextamp ff_node "__name:=${ff#/}" > "$out_dir/ff_node.log" 2>&1 & pids+=($!)
rosrun flextamp kautham_node "__name:=${motion#/}" _ik_time:=3 > "$out_dir/kautham_node.log" 2>&1 & pids+=($!)
echo "=== TAMP client on $config"
"$PWD/install/flextamp/lib/flextamp/tamp_client.py" "$config" --out "$task" --planner "$ff" --motion "$motion"
problem=$(/usr/bin/python3 -c "from flextamp.config import read_config; import sys; print(read_config(sys.argv[1]).kautham)" "$config")
"$PWD/install/flextamp/lib/flextamp/render_task.py" "$problem" "$task"
echo "=== demo done: task file $task, pictures beside it (server logs in $out_dir)"
