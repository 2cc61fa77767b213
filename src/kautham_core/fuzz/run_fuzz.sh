#!/usr/bin/env bash
# Fuzzes the motion core's readers (problem, URDF, meshes, control sets, task files, planners) and
# the Scene built from them with libFuzzer under ASan+UBSan for SECONDS (default 600).
# Input format: fuzz_target.h. Seeds: the demo's and the tests' files, joined in that format, and
# the small problems below. Crashing inputs land in src/kautham_core/fuzz/regressions/.
#   run_fuzz.sh [SECONDS] [JOBS]   JOBS > 0: fork mode, going on after a finding (-ignore_crashes)
set -euo pipefail
cd "$(dirname "$0")"
here="$PWD"
seconds="${1:-600}"
jobs="${2:-0}"
root=../../..
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
command -v clang++ >/dev/null || $SUDO apt-get install -y -qq --no-install-recommends clang
major=$(clang++ --version | sed -n 's/.*version \([0-9]*\).*/\1/p' | head -1)
ls /usr/lib/llvm-"$major"/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a >/dev/null 2>&1 ||
  $SUDO apt-get install -y -qq --no-install-recommends "libclang-rt-$major-dev"
work="${TMPDIR:-/tmp}/flextamp-core-fuzz"
mkdir -p "$work/obj" "$work/corpus"

# The core's sources (src/kautham_core/CMakeLists.txt), one compile at a time.
flags=(-std=c++17 -O1 -g -fsanitize=address,undefined -I.. -I/usr/include/eigen3 -I/usr/include/ompl-1.5)
objects=()
for f in xml_input pose problem robot_model controls geometry parametrisation row_codec collision_world motion_bound scene \
         motion_validator planner_registry planner ik session task_file; do
  o="$work/obj/$f.o"
  if [ ! -f "$o" ] || [ "../$f.cpp" -nt "$o" ] || [ -n "$(find .. -maxdepth 1 -name '*.h' -newer "$o")" ]; then
    clang++ "${flags[@]}" -fsanitize=fuzzer-no-link -c "../$f.cpp" -o "$o"
  fi
  objects+=("$o")
done
clang++ "${flags[@]}" -fsanitize=fuzzer fuzz_readers.cpp "${objects[@]}" -o "$work/fuzz_readers" \
  -lompl -lfcl -lccd -loctomap -loctomath -lassimp -lurdfdom_model -lurdfdom_world -ltinyxml2 -lconsole_bridge -lCoin \
  -lboost_serialization -lboost_filesystem -lboost_system -lpthread

# join OUT PROBLEM [NAME=FILE ...]: one input of the split format.
join() {
  local out="$1" problem="$2"; shift 2
  { cat "$problem"; for nf in "$@"; do printf '\n@@ %s\n' "${nf%%=*}"; cat "${nf#*=}"; done; } > "$work/corpus/$out"
}
demo=$root/demo/tiago_kitchen
models=(models/tiago.urdf=$demo/models/tiago.urdf models/counter.urdf=$demo/models/counter.urdf
        models/can.urdf=$demo/models/can.urdf models/glass.urdf=$demo/models/glass.urdf
        models/meshes/base.stl=$demo/models/meshes/base.stl models/meshes/head.dae=$demo/models/meshes/head.dae)
join demo_base "$demo/tiago_kitchen_base.xml" "${models[@]}" controls/base.cntr=$demo/controls/base.cntr
join demo_arm_A "$demo/tiago_kitchen_arm_A.xml" "${models[@]}" controls/arm_counterA.cntr=$demo/controls/arm_counterA.cntr
join demo_arm_B "$demo/tiago_kitchen_arm_A.xml" "${models[@]}" controls/arm_counterA.cntr=$demo/controls/arm_counterB.cntr
ff=$root/test/data/kautham/freeflyer
join freeflyer "$ff/lshape_through_hole.xml" lshape.urdf=$ff/lshape.urdf wall.urdf=$ff/wall.urdf flyer.cntr=$ff/flyer.cntr
join freeflyer_task "$ff/lshape_through_hole.xml" lshape.urdf=$ff/lshape.urdf wall.urdf=$ff/wall.urdf flyer.cntr=$ff/flyer.cntr \
  task.xml=$root/test/data/task/golden_task.xml
for f in $demo/*.xml $demo/models/*.urdf $demo/controls/*.cntr $ff/* $root/test/data/task/*.xml; do
  cp "$f" "$work/corpus/file_$(basename "$f")"
done

# Small problems: a two-link arm (revolute + prismatic) among STL, OBJ, Inventor and VRML meshes, control sets
# for robot and obstacles, named and vector queries, an initial attachment, a planner file.
cat > "$work/corpus/small_arm" <<'SEED'
<?xml version="1.0"?>
<Problem name="arm">
  <Robot robot="arm.urdf" scale="1">
    <Limits name="X" min="-1" max="1"/><Limits name="Y" min="-1" max="1"/>
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0.3"/>
    <InvKinematic name="tip"/>
  </Robot>
  <Obstacle obstacle="block.urdf" scale="0.5">
    <Limits name="Z" min="0" max="2"/>
    <Home X="1" Y="0" Z="0.5" WX="1" WY="0" WZ="0" TH="0"/>
    <KauthamName name="block"/><Collision enabled="true"/>
  </Obstacle>
  <Obstacle obstacle="block.urdf"><Home X="-1" Y="0" Z="0"/></Obstacle>
  <Controls robot="arm.cntr" obstacle="obs.cntr"/>
  <InitialAttachedObstacle robot="arm" link="tip" obstacle="block"/>
  <Planner>
    <Parameters><Name>omplPRM</Name><Parameter name="_Max Planning Time">1</Parameter>
      <Parameter name="MaxNearestNeighbors">10</Parameter><Parameter name="Sampler">3</Parameter></Parameters>
    <Queries>
      <Query><RobotControl name="arm/shoulder" init="0.2" goal="0.8"/><ObstacleControl name="lift" default="0.3"/></Query>
      <Query><Init>0.1 0.2 0.3</Init><Goal>0.9 0.8 0.7</Goal><InitObs>0.5</InitObs></Query>
    </Queries>
  </Planner>
</Problem>
@@ arm.urdf
<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><collision><geometry><mesh filename="meshes/base.stl" scale="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.5 0 0" rpy="0 1.57 0"/><geometry><cylinder radius="0.05" length="1"/></geometry></collision>
    <visual><geometry><mesh filename="meshes/upper.obj"/></geometry></visual></link>
  <link name="tip"><visual><geometry><sphere radius="0.1"/></geometry></visual></link>
  <link name="head"><collision><geometry><mesh filename="package://arm/meshes/head.iv"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_velocity="0"/></joint>
  <joint name="j2" type="prismatic"><parent link="upper"/><child link="tip"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j3" type="fixed"><parent link="base"/><child link="head"/><origin xyz="0 0 0.2"/></joint>
</robot>
@@ block.urdf
<?xml version="1.0"?>
<robot name="block"><link name="b"><collision><geometry><mesh filename="file://meshes/block.obj"/></geometry></collision>
  <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision><visual><geometry><mesh filename="meshes/block.wrl"/></geometry></visual></link></robot>
@@ arm.cntr
<?xml version="1.0"?>
<ControlSet>
  <Offset><DOF name="arm/X1" value="0"/><DOF name="arm/X2" value="0"/></Offset>
  <Control name="shoulder" eigValue="2"><DOF name="arm/upper" value="1"/><DOF name="arm/X" value="0.1"/></Control>
  <Control name="reach"><DOF name="arm/tip" value="1"/></Control>
  <Control name="turn"><DOF name="arm/X3" value="1"/><DOF name="arm/Y" value="-0.5"/></Control>
</ControlSet>
@@ obs.cntr
<ControlSet><Control name="lift"><DOF name="block/Z" value="1"/></Control></ControlSet>
@@ meshes/base.stl
solid t
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 0 1 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 0 0 1
endloop
endfacet
endsolid t
@@ meshes/upper.obj
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
f 1 2 3
f 1 3 4
f 2 3 4
@@ meshes/head.iv
#Inventor V2.1 ascii
Separator { Translation { translation 0 0 0.1 } Cube { width 0.1 height 0.1 depth 0.1 } Sphere { radius 0.05 } }
@@ meshes/block.obj
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
f 1 2 3
f 1 3 4
@@ meshes/block.wrl
#VRML V2.0 utf8
Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } }
@@ planner.xml
<Planner><Parameters><Name>omplRRTStar</Name><Parameter name="Range">0.1</Parameter></Parameters></Planner>
SEED
# A problem given as text only, a mesh-only robot in COLLADA, a multi-robot scene with a task file.
cat > "$work/corpus/small_two_robots" <<'SEED'
<Problem name="two">
  <Robot robot="r.urdf"><Limits name="X" min="0" max="2"/><Limits name="Z" min="-1" max="1"/></Robot>
  <Robot robot="r.urdf"><KauthamName name="r2"/><Home X="1" Y="1" Z="0" WX="0" WY="0" WZ="1" TH="3.14"/>
    <Limits name="Y" min="0" max="2"/></Robot>
  <Obstacle obstacle="m.urdf"><Home X="0.5" Y="0.5" Z="0"/><Collision enabled="false"/></Obstacle>
  <Planner><Queries><Query><Init>0.5 0.5 0.5 0.5</Init><Goal>0.5 0.5 0.5 0.5</Goal></Query></Queries></Planner>
</Problem>
@@ r.urdf
<robot name="r"><link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
<link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
<joint name="ab" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.2 0 0" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/></joint></robot>
@@ m.urdf
<robot name="m"><link name="m"><visual><geometry><mesh filename="m.dae" scale="1 2 1"/></geometry></visual></link></robot>
@@ m.dae
<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="cm" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
<technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
@@ task.xml
<Task name="two.xml"><Initialstate><Object object="m">0 0 0 0 0 1 0</Object></Initialstate>
<Transit><Conf>0 0 0 0 0 0 1 0 1 1 0 0 0 0 1 0</Conf></Transit>
<Transfer object="m" robot="1" link="1"><Conf>1 2 3</Conf></Transfer></Task>
SEED
# PLY and OFF meshes.
cat > "$work/corpus/small_ply" <<'SEED'
<Problem><Robot robot="p.urdf"/></Problem>
@@ p.urdf
<robot name="p"><link name="a"><collision><geometry><mesh filename="meshes/block.ply"/></geometry></collision>
  <collision><geometry><mesh filename="meshes/block.off"/></geometry></collision></link></robot>
@@ meshes/block.off
OFF
4 2 0
0 0 0
1 0 0
0 1 0
0 0 1
3 0 1 2
3 0 2 3
@@ meshes/block.ply
ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
0 0 1
3 0 1 2
3 0 2 3
SEED
cp regressions/* "$work/corpus/" 2>/dev/null || true

cat > "$work/readers.dict" <<'DICT'
"\x0a@@ "
"\x0a@@ r.urdf\x0a"
"\x0a@@ m.stl\x0a"
"\x0a@@ c.cntr\x0a"
"<Problem>"
"<Robot robot=\"r.urdf\">"
"<Obstacle obstacle=\"r.urdf\">"
"<Limits name=\"X\" min=\"0\" max=\"1\"/>"
"<Home X=\"0\" Y=\"0\" Z=\"0\" WX=\"0\" WY=\"0\" WZ=\"1\" TH=\"0\"/>"
"<KauthamName name=\"a\"/>"
"<Controls robot=\"c.cntr\"/>"
"<InitialAttachedObstacle robot=\"0\" link=\"0\" obstacle=\"a\"/>"
"<Planner>"
"<Parameters>"
"<Name>omplRRTConnect</Name>"
"<Parameter name=\"Range\">"
"<Queries><Query>"
"<Init>"
"<Goal>"
"<InitObs>"
"<RobotControl name=\"a\" init=\"0\" goal=\"1\"/>"
"<ControlSet>"
"<Control name=\"a\">"
"<DOF name=\"r/X\" value=\"1\"/>"
"<Offset>"
"<robot name=\"r\">"
"<link name=\"a\">"
"<joint name=\"j\" type=\"revolute\">"
"<parent link=\"a\"/>"
"<child link=\"b\"/>"
"<axis xyz=\"0 0 1\"/>"
"<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
"<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>"
"<collision>"
"<visual>"
"<geometry>"
"<box size=\"1 1 1\"/>"
"<cylinder radius=\"1\" length=\"1\"/>"
"<sphere radius=\"1\"/>"
"<mesh filename=\"m.stl\"/>"
"<Task>"
"<Initialstate>"
"<Object object=\"a\">"
"<Transit>"
"<Transfer object=\"a\" robot=\"0\" link=\"0\">"
"<Conf>"
"nan"
"inf"
"-1e308"
"OFF"
"ply"
"solid "
"#Inventor V2.1 ascii"
"#VRML V2.0 utf8"
"1e400"
"package://"
"file://"
".stl"
".dae"
".obj"
".ply"
".iv"
".wrl"
".off"
DICT

cd "$work"  # read_problem_text looks beside the current directory
mode=()
[ "$jobs" -gt 0 ] && mode=(-fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
# Coin's SoDB::init, run once per process, keeps a field instance that LeakSanitizer reports at
# exit; libFuzzer then writes the empty input as crash-da39a3ee... (not a finding).
# assimp's readers leak a few KB on some malformed files (ASCII STL, truncated PLY): inside assimp,
# bounded per file, not ours to fix; the core's own leaks are still reported.
printf 'leak:SoSFTime::createInstance\nleak:libassimp.so\n' > "$work/lsan.supp"
status=0
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$work/lsan.supp" \
"$work/fuzz_readers" "$work/corpus" -dict="$work/readers.dict" "${mode[@]}" -max_total_time="$seconds" -max_len=32768 -timeout=10 \
  -rss_limit_mb=2048 -close_fd_mask=1 -artifact_prefix="$here/regressions/" -print_final_stats=1 </dev/null || status=$?
find "$here/regressions" -name "crash-*" -empty -delete
exit "$status"
