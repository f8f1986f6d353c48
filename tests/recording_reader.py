"""A shelfbot `.rrd` as tests read it back: rerun's own reader (rerun.chunk.RrdReader)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from rerun.chunk import RrdReader


class ReadRecording:
    """The recording and blueprint stores of one `.rrd` file, by entity path."""

    def __init__(self, path: Path) -> None:
        reader = RrdReader(path)
        self.chunks = reader.stream().to_chunks()
        blueprints = reader.blueprints()
        self.blueprint = reader.stream(store=blueprints[0]).to_chunks() if blueprints else []

    def entities(self) -> set[str]:
        """Every entity path that holds data."""
        return {c.entity_path for c in self.chunks}

    def column(self, entity: str, component: str) -> list:
        """Every row of one component at one entity, over all its chunks, in file order."""
        rows: list = []
        for chunk in self.chunks:
            batch = chunk.to_record_batch()
            if chunk.entity_path == entity and component in batch.schema.names:
                rows += batch.column(component).to_pylist()
        return rows

    def scalars(self, entity: str) -> np.ndarray:
        """A Scalars series' values."""
        return np.array([row[0] for row in self.column(entity, "Scalars:scalars")], float)

    def views(self) -> dict[str, str]:
        """The blueprint's views: space origin -> view class (3D, 2D, TimeSeries, ...)."""
        views = {}
        for chunk in self.blueprint:
            batch = chunk.to_record_batch()
            if "ViewBlueprint:class_identifier" in batch.schema.names:
                kind = batch.column("ViewBlueprint:class_identifier").to_pylist()[0][0]
                origin = batch.column("ViewBlueprint:space_origin").to_pylist()[0][0]
                views[origin] = kind
        return views
