"""shelfbot's engine: configs, skill registry, planning, execution, backends."""
