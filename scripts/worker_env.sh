#!/usr/bin/env bash
# roslaunch's env-loader for worker sets on other machines (launch/tamp_workers.launch): the
# workspace this copy is installed in, then the node's command.
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../../../setup.bash"
exec "$@"
