"""The task planning server seen from the client: ff_node's PlanPDDL (which says why it failed),
else the original /FFPlan (which only says that it failed)."""
import rospy

from flextamp import srv
from flextamp.errors import ServerLost, TaskPlanningError, planning_failure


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
            raise planning_failure(response.message, domain, problem)
        return list(response.plan)
