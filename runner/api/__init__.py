"""The typed public contract that skills and backends import (issue 11)."""
