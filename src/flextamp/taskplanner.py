"""The task planning server seen from the client: ff_node's PlanPDDL (which says why it failed),
else the original /FFPlan (which only says that it failed).

domain and problem are file names, or PDDL text (replanning): PlanPDDL takes either; /FFPlan is
given the text in temporary files. `excludes` says whether the planner can be told ground actions
to leave out (PlanPDDL's `exclude`; /FFPlan cannot): replanning excludes a failed step only then.
Each call has a deadline (`timeout`), and PlanPDDL is given that much time to plan."""
import os
import tempfile

import rospy

from flextamp import deadline, srv
from flextamp.errors import ServerLost, TaskPlanningError, planning_failure


class TaskPlanner:
    def __init__(self, namespace="/ff_node", timeout=60.0):
        self._timeout = timeout
        try:
            rospy.wait_for_service(f"{namespace}/PlanPDDL", timeout=min(timeout, 2.0))
            self._rich = rospy.ServiceProxy(f"{namespace}/PlanPDDL", srv.PlanPDDL, persistent=True)
        except rospy.ROSException:
            self._rich = None
            rospy.wait_for_service("/FFPlan", timeout=timeout)
            self._plain = rospy.ServiceProxy("/FFPlan", srv.Plan, persistent=True)
        self.excludes = self._rich is not None and hasattr(srv.PlanPDDLRequest(), "exclude")

    def __call__(self, problem, domain, exclude=()):
        if exclude and not self.excludes:
            raise ValueError("this task planner cannot exclude ground actions (see `excludes`)")
        try:
            if self._rich is None:
                return self._plain_plan(problem, domain)
            request = dict(domain=domain, problem=problem, time_limit=self._timeout, search="")
            if self.excludes:
                request["exclude"] = list(exclude)
            response = deadline.call(self._rich, self._answer_time(), **request)
        except deadline.DeadlinePassed:
            raise ServerLost(f"the task planner did not answer within {self._answer_time():g} s (--timeout, and 2 s to answer)") from None
        except rospy.ServiceException as e:
            raise ServerLost(f"the task planner stopped answering ({e})")
        status = getattr(response, "status", "solved" if response.success else "")
        if not response.success:
            if "(define" in problem:
                failure = TaskPlanningError(f"the task planner found no plan for the replanning task: {response.message}")
            else:
                failure = planning_failure(response.message, domain, problem)
            if status and isinstance(failure, TaskPlanningError):
                failure = TaskPlanningError(f"{failure} [{status}]")
            raise failure
        return list(response.plan)

    def _answer_time(self):
        """PlanPDDL plans for `timeout` seconds, then answers: a little longer to wait for it."""
        return self._timeout + 2 if self._timeout else 0

    def _plain_plan(self, problem, domain):
        with tempfile.TemporaryDirectory(prefix="flextamp-pddl-") as folder:
            files = []
            for name, text in (("domain.pddl", domain), ("problem.pddl", problem)):
                if "(define" in text:
                    path = os.path.join(folder, name)
                    with open(path, "w") as f:
                        f.write(text)
                    text = path
                files.append(text)
            response = deadline.call(self._plain, self._answer_time(), problem=files[1], domain=files[0])
        if not response.response:
            raise TaskPlanningError(f"the task planner found no plan for {problem if '(define' not in problem else 'the replanning task'} "
                                    "(see the ff_node log)")
        return list(response.plan)
