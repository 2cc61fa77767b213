#!/usr/bin/env bash
# roslaunch's env-loader for worker sets on other machines (launch/tamp_workers.launch): sources
# the workspace this copy belongs to (the nearest folder above holding setup.bash, or install/setup.bash:
# the install space, or a checkout with its build), then runs the node's command.
dir="$(cd "$(dirname "$0")" && pwd)"
while [ "$dir" != "/" ]; do
  for setup in "$dir/setup.bash" "$dir/install/setup.bash"; do
    if [ -f "$setup" ]; then
      source "$setup"
      exec "$@"
    fi
  done
  dir="$(dirname "$dir")"
done
echo "worker_env.sh: no setup.bash above $(dirname "$0")" >&2
exit 1
