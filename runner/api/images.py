"""The reference images a product's grasps point to: where a view's depth file is, how to read and
store one (16-bit depth PNGs in DEPTH_UNIT [m] per count).

Re-exports of runner.reference_image (OpenCV PNG I/O); a skill imports them from here.
"""

from runner.reference_image import DEPTH_UNIT, depth_counts, depth_path_for, read_depth, store_png

__all__ = ["DEPTH_UNIT", "depth_counts", "depth_path_for", "read_depth", "store_png"]
