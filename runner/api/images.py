"""The reference images a product's grasps point to: where a view's depth file is, how to read it.

Re-exports of runner.reference_image (OpenCV PNG I/O); a skill imports them from here.
"""

from runner.reference_image import DEPTH_UNIT, depth_path_for, read_depth

__all__ = ["DEPTH_UNIT", "depth_path_for", "read_depth"]
