#!/usr/bin/python3
"""A PNG of RViz itself showing a task file's scene, drawn headless under a virtual X server.

usage: rosrun flextamp rviz_snapshot.py PROBLEM.xml TASK.xml OUT.png [--at N] [--config FILE.rviz]

Starts Xvfb, then launch/view_task.launch (kautham_node, robot_state_publisher, RViz with our
configuration) with a ROS master of its own on a free port (nothing of a running ROS graph is
touched), plays the task up to its N-th configuration (default: the end of the first Transfer, the object in
hand), waits until RViz's picture stops changing and saves the screen, which is RViz's window
(no window manager: the window fills the screen at the size of the configuration).
Exit status: 0 written; 1 something failed (the reason is printed); 3 no X server could start
(Xvfb missing, or it failed), so no picture can be taken here.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

import rospkg
import yaml
from roslib.packages import find_node

from flextamp.errors import ConfigError
from flextamp.taskfile import read_task

NO_X_SERVER = 3


def start_xvfb(size):
    """(process, display) of a new Xvfb on a free display; raises OSError why not."""
    read_end, write_end = os.pipe()
    try:
        xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", f"{size[0]}x{size[1]}x24", "-nolisten", "tcp"],
                                pass_fds=[write_end], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    finally:
        os.close(write_end)
    with os.fdopen(read_end) as r:
        number = r.readline().strip()  # empty when Xvfb died before opening a display
    if not number:
        reason = xvfb.communicate(timeout=10)[1].decode(errors="replace").strip().splitlines()
        raise OSError(f"Xvfb did not start: {reason[-1] if reason else 'no reason given'}")
    return xvfb, ":" + number


def window_size(config):
    """Width and height of the window the RViz configuration asks for."""
    with open(config) as f:
        geometry = yaml.safe_load(f).get("Window Geometry", {})
    return geometry.get("Width", 1000), geometry.get("Height", 700)


def settled_picture(display, timeout, quiet_for=3.0):
    """The screen once it has not changed for quiet_for seconds (RViz has drawn what it was sent)."""
    from PIL import ImageChops, ImageGrab
    deadline, last, since = time.monotonic() + timeout, None, time.monotonic()
    while True:
        picture = ImageGrab.grab(xdisplay=display)
        if last is None or ImageChops.difference(picture, last).getbbox():
            last, since = picture, time.monotonic()
        elif time.monotonic() - since >= quiet_for or time.monotonic() > deadline:
            return picture
        time.sleep(0.5)


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def stop(process):
    if process.poll() is None:
        process.send_signal(signal.SIGINT)  # roslaunch brings its nodes down on SIGINT; rospy ends
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problem")
    parser.add_argument("task")
    parser.add_argument("out")
    parser.add_argument("--at", type=int, metavar="N", help="configurations to play first (default: to the end of the first Transfer)")
    parser.add_argument("--config", help="RViz configuration (default: the package's rviz/flextamp.rviz)")
    parser.add_argument("--timeout", type=float, default=60, help="seconds for the replay, and again for RViz to settle (default 60)")
    args = parser.parse_args()
    package = rospkg.RosPack().get_path("flextamp")
    config = os.path.abspath(args.config or os.path.join(package, "rviz/flextamp.rviz"))
    try:
        _, segments = read_task(args.task)
    except ConfigError as e:  # names the file, the line and what is wrong
        print(f"rviz_snapshot: {e}", file=sys.stderr)
        return 1
    at = args.at
    if at is None:
        first_transfer = next((i for i, s in enumerate(segments) if s.kind == "Transfer"), len(segments) - 1)
        at = sum(len(s.rows) for s in segments[:first_transfer + 1])

    try:
        xvfb, display = start_xvfb(window_size(config))
    except OSError as e:  # Xvfb not installed, or no display it could open
        print(f"rviz_snapshot: no X server: {e}", file=sys.stderr)
        return NO_X_SERVER
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # so that the X server and the nodes are stopped
    launch = player = None
    try:
        env = dict(os.environ, DISPLAY=display, ROS_MASTER_URI=f"http://localhost:{free_port()}", ROS_HOSTNAME="localhost")
        log = tempfile.TemporaryFile()
        # By path: where the sources are on ROS_PACKAGE_PATH too (the tests), the name is ambiguous.
        launch = subprocess.Popen(["roslaunch", os.path.join(package, "launch/view_task.launch"), "task:=", "rviz:=true", f"rviz_config:={config}"],
                                  env=env, stdout=log, stderr=subprocess.STDOUT)
        player = subprocess.Popen([find_node("flextamp", "play_task.py")[0], args.problem, args.task, "--rate", "200", "--until", str(at)],
                                  env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + args.timeout
        while player.poll() is None and launch.poll() is None and time.monotonic() < deadline:
            time.sleep(0.5)
        if player.poll() != 0 or launch.poll() is not None:
            stop(player)
            log.seek(0)
            why = player.stderr.read().strip() or (f"not done in {args.timeout:g} s" if launch.poll() is None else "roslaunch ended")
            print(f"rviz_snapshot: the replay failed: {why}\n{log.read().decode(errors='replace')[-2000:]}", file=sys.stderr)
            return 1
        picture = settled_picture(display, args.timeout)
        picture.save(args.out)
        print(f"rviz_snapshot: {os.path.abspath(args.out)} ({picture.size[0]}x{picture.size[1]}, configuration {at} of {args.task})")
        return 0
    finally:
        for process in (player, launch):
            if process:
                stop(process)
        xvfb.terminate()
        xvfb.wait()


if __name__ == "__main__":
    sys.exit(main())
