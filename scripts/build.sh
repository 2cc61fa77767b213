#!/usr/bin/env bash
# Installs what is missing, then builds the package with colcon into build/ and install/.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"   # Debian's python3 (rospy) before any pyenv shim

bash scripts/install_deps.sh

first_build=0
[ -f install/flextamp/share/flextamp/package.xml ] || first_build=1
args=(--base-paths . --packages-select flextamp
      --cmake-args -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release)
colcon build "${args[@]}"
# A first clean catkin build caches an empty PYTHONPATH in setup_cached.sh; configuring again fixes it.
if [ "$first_build" -eq 1 ]; then
  colcon build "${args[@]}" --cmake-force-configure
fi
