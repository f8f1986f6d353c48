"""Motion and manipulation planning: IK, OMPL joint-space planning, TOPPRA timing, task planner (4.5)."""
