"""Built-in skills of shelfbot, declared in `skills.catalog` and imported when first used."""
