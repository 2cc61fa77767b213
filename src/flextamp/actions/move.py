"""Move: switch to the move's control file and plan between its two configurations; a Move
defined only the other way round serves reversed."""
import dataclasses

from flextamp.actions import ActionHandler, StepReport, register
from flextamp.errors import ConfigError, MotionError, StepFailure
from flextamp.taskfile import Segment


class Move(ActionHandler):
    roles = ("robot", "region_from", "region_to")
    fixed_roles = {r: "its two configurations are the robot's at two regions" for r in ("region_from", "region_to")}

    @classmethod
    def variants(cls, action, arguments):
        """The move as written and, with its two configurations, the move back."""
        forth = [(arguments, action)]
        if len(arguments) != 3 or len(action.confs) != 2:
            return forth
        robot, there, back = arguments
        return forth + [([robot, back, there], dataclasses.replace(action, confs=action.confs[::-1]))]

    def validate(self):
        if len(self.action.confs) != 2:
            raise ConfigError(f"{self.where}: needs two configurations (two <Conf>, or <InitControls> and <GoalControls>)")
        super().validate()

    def plan(self):
        a, motion = self.action, self.run.motion
        try:
            rows, t = motion.path(a.confs[0], a.confs[1], a.control_file)
        except MotionError as e:
            raise StepFailure(self.step.index, self.step.text, [("path", str(e))])
        held = self.run.holding.get(a.robot)
        self.run.segments.append(Segment("Transfer", rows, held.obj, a.robot, held.link) if held else Segment("Transit", rows))
        return StepReport(f"carrying {held.obj}" if held else "empty-handed", t, len(rows))


register("move", Move)
