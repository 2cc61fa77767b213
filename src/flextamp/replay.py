"""A task file replayed through the motion server: the client side's one replay, for play_task.py
(RViz), and the rostest's check of every task file it plans (test/ros/test_tamp_demo.py). The
motion core's kautham_snapshot replays in C++ for pictures, with the core's reader."""


def replay(motion, objects, segments, place_every=True):
    """Steps the server's scene through a task file (read_task's objects and segments): places the
    objects now, and returns the steps: every configuration in turn, a Transfer attaching its object
    to its link at its first configuration and detaching it after its last. Each step yields
    (segment index, configuration index, row) once the scene stands there: a caller that stops early
    leaves it there. place_every=False places the robots only where the carried objects need it (a
    Transfer's first and last configurations), for a caller that gives each row to the server itself
    (CheckCollision takes the configuration): half the requests."""
    for name, pose in objects:
        motion.set_object_pose(name, pose)
    return _steps(motion, segments, place_every)


def _steps(motion, segments, place_every):
    for k, segment in enumerate(segments):
        carrying = segment.kind == "Transfer" and segment.rows
        for i, row in enumerate(segment.rows):
            if place_every or (carrying and i in (0, len(segment.rows) - 1)):
                motion.place_robots(row)
            if carrying and i == 0:
                motion.attach(segment.robot, segment.link, segment.obj)
            yield k, i, row
        if carrying:
            motion.detach(segment.obj)
