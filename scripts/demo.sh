#!/usr/bin/env bash
# The main job, as far as it is built: the task level of the TIAGo kitchen demo.
# The motion planning server and the TAMP client are not built yet; this says so at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
set +u; source install/setup.bash; set -u
pddl=demo/tiago_kitchen/pddl
for problem in "$pddl"/redcan_a_to_b.pddl "$pddl"/both_cans_a_to_b.pddl; do
  echo "=== task plan for $problem"
  rosrun flextamp ff -o "$pddl/domain.pddl" -f "$problem"
done
cat <<'MSG'
Not built yet: the motion planning server (kautham_node), the TAMP client and the kitchen scene.
`make demo` will run the whole TAMP instance once they exist; for now it shows the task level.
MSG
