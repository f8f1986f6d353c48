"""The embedded simulator: the plant the controllers are judged against (never imports `skills`)."""
