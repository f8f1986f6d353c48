"""Built-in skills of shelfbot, registered by the `@skill` decorator of runner.registry."""

# Modules scanned for @skill-decorated classes; third-party skills come through
# the entry-point group "shelfbot.skills" instead.
BUILTIN_MODULES: tuple[str, ...] = (
    "skills.planned_move",
    "skills.visual_servo",
    "skills.interpolated_move",
    "skills.slipping_avoidance",
    "skills.reconnect",
    "skills.release",
    "skills.push",
    "skills.pivot_move",
    "skills.rub_calibration",
)
