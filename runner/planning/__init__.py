"""Motion and manipulation planning: IK, OMPL joint-space planning, TOPPRA timing, task planner (4.5).

Entry point for the CLI: `runner.planning.task_planner.plan_task(task, library, cell, *, workers)`
returns a frozen `TaskPlan` (runner.planning.task_plan) with `to_dict()`; `runner.dry_run.summary(plan)` words it for people.
Single requests: `ManipulatorPlanner.plan` (Algorithm 1's `plan`); Algorithm 1 itself is the
`pivot_move` skill's `PivotingPlan`, reached through the registry (`pivot_aware`), never imported;
the section 4.1 planner is `vertical_object_planner`.
All poses are in the robot base frame.
"""
