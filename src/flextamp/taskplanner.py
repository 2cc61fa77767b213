"""The task planning server seen from the client: ff_node's PlanPDDL (which says why it failed),
else the original /FFPlan (which only says that it failed)."""
import re

import rospy

from flextamp import srv
from flextamp.errors import ConfigError, ServerLost, TaskPlanningError

# PlanPDDL reports a file it could not read as "file:line:column: ...".
PARSE_ERROR = re.compile(r"^(?P<file>[^\n]+?):\d+:\d+: ")


def failure(message, domain, problem):
    """The error for a failed PlanPDDL: a configuration error when a PDDL file is broken."""
    m = PARSE_ERROR.match(message or "")
    if m and m.group("file") in (domain, problem):
        return ConfigError(f"{message} (PDDL file named by the configuration)")
    return TaskPlanningError(f"the task planner found no plan for {problem}: {message or 'no reason given'}")


class TaskPlanner:
    def __init__(self, namespace="/ff_node", timeout=30.0):
        try:
            rospy.wait_for_service(f"{namespace}/PlanPDDL", timeout=min(timeout, 2.0))
            self._rich = rospy.ServiceProxy(f"{namespace}/PlanPDDL", srv.PlanPDDL, persistent=True)
        except rospy.ROSException:
            self._rich = None
            rospy.wait_for_service("/FFPlan", timeout=timeout)
            self._plain = rospy.ServiceProxy("/FFPlan", srv.Plan, persistent=True)

    def __call__(self, problem, domain):
        try:
            if self._rich is None:
                response = self._plain(problem=problem, domain=domain)
                if not response.response:
                    raise TaskPlanningError(f"the task planner found no plan for {problem} (see the ff_node log)")
                return list(response.plan)
            response = self._rich(domain=domain, problem=problem, time_limit=0, search="")
        except rospy.ServiceException as e:
            raise ServerLost(f"the task planner stopped answering ({e})")
        if not response.success:
            raise failure(response.message, domain, problem)
        return list(response.plan)
