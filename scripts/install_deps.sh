#!/usr/bin/env bash
# Installs every Debian package flextamp needs (build, run, test), in one apt line.
# Does nothing when all are present. Works on Debian 12 and 13; root or sudo.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  ros-core-dev catkin python3-rospy python3-rostest python3-rosunit python3-rosservice rosbash
  python3-roslaunch ros-message-generation ros-std-msgs ros-geometry-msgs
  python3-std-msgs python3-geometry-msgs
  ros-sensor-msgs ros-visualization-msgs python3-sensor-msgs python3-visualization-msgs
  ros-robot-state-publisher libtf2-ros-dev python3-tf2-ros rviz xvfb
  libactionlib-dev python3-actionlib ros-actionlib-msgs libactionlib-msgs-dev python3-actionlib-msgs
  libompl-dev libfcl-dev libassimp-dev liburdfdom-dev liburdfdom-headers-dev liburdf-dev
  libcoin-dev libeigen3-dev libtinyxml2-dev libgtest-dev
  python3-lxml python3-pytest python3-numpy python3-pil python3-matplotlib python3-paramiko
  colcon python3-colcon-ros python3-colcon-cmake python3-colcon-bash python3-colcon-output
  python3-colcon-parallel-executor python3-colcon-package-selection python3-colcon-defaults
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install_deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
