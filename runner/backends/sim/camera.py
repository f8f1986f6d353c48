"""The eye-in-hand RGB-D camera: textured product faces and plain fixture boxes, with noise.

Each visible planar face is drawn by its own homography: every pixel of the face's
bounding box is mapped back into the face's texture (inverse warp), and the pixel's depth
is the ray's intersection with the face plane, kept where it is nearer than what the
z-buffer holds. Faces are culled when they look away or reach behind the camera. Product
faces (object frame at the bottom-face centre, x out of the front): front +x, back -x,
left +y, right -y, top +z, bottom -z; a texture's columns run along `right = up x n`,
rows down `up` (+z for the side faces, -x for the top, +x for the bottom).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

from runner.api.observations import Intrinsics, RGBDImage
from runner.backends.sim.camera_noise import NoiseBank
from runner.backends.sim.exceptions import SimParameterError
from runner.backends.sim.object_truth import box_size

NEAR = 0.02  # [m] faces with a corner nearer than this are not drawn
CULL_MARGIN = (
    1e-6  # [m] faces the camera is this far behind are culled before their corners are formed
)
BACKGROUND = np.array([40, 44, 52], dtype=np.uint8)
FIXTURE_GREY = 170.0
# face: (normal, up) in the box frame
FACES = {
    "front": ((1, 0, 0), (0, 0, 1)),
    "back": ((-1, 0, 0), (0, 0, 1)),
    "left": ((0, 1, 0), (0, 0, 1)),
    "right": ((0, -1, 0), (0, 0, 1)),
    "top": ((0, 0, 1), (-1, 0, 0)),
    "bottom": ((0, 0, -1), (1, 0, 0)),
}
# face: (n, up, right = up x n) as arrays
FACE_AXES = {
    face: (np.array(n, float), np.array(up, float), np.cross(up, n).astype(float))
    for face, (n, up) in FACES.items()
}


@dataclass(frozen=True)
class CameraParams:
    """Pinhole intrinsics [px], rate [Hz], depth_noise [m] and rgb_noise [grey levels] std."""

    width: int = 640
    height: int = 480
    fx: float = 615.0
    fy: float = 615.0
    cx: float = 320.0
    cy: float = 240.0
    rate: float = 30.0
    depth_noise: float = 0.001
    rgb_noise: float = 2.0

    def __post_init__(self) -> None:
        if self.width <= 0 or self.height <= 0 or not self.rate > 0:
            raise SimParameterError("camera needs a positive image size and rate", self)

    @staticmethod
    def from_config(camera) -> CameraParams:
        """From a cell's `camera:` block (runner.config.cell.CameraConfig)."""
        return CameraParams(
            camera.width,
            camera.height,
            camera.fx,
            camera.fy,
            camera.cx,
            camera.cy,
            camera.rate,
            camera.depth_noise,
        )

    def intrinsics(self) -> Intrinsics:
        return Intrinsics(self.fx, self.fy, self.cx, self.cy, self.width, self.height)


def homography(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """H (3,3) with dst ~ H src for 4 point pairs (4, 2), by the direct linear transform."""
    rows = []
    for (x, y), (u, v) in zip(src, dst):
        rows.append([x, y, 1, 0, 0, 0, -u * x, -u * y])
        rows.append([0, 0, 0, x, y, 1, -v * x, -v * y])
    h = np.linalg.solve(np.array(rows, dtype=float), dst.reshape(-1).astype(float))
    return np.append(h, 1.0).reshape(3, 3)


def face_corners(
    T_world_box: np.ndarray, size: np.ndarray, centre: np.ndarray, face: str
) -> np.ndarray:
    """World corners (4, 3) of a box face, ordered top-left, top-right, bottom-right, bottom-left."""
    n, up, right = FACE_AXES[face]
    half_r, half_u = np.abs(right) @ size / 2, np.abs(up) @ size / 2
    c = centre + n * (np.abs(n) @ size / 2)
    local = [
        c - right * half_r + up * half_u,
        c + right * half_r + up * half_u,
        c + right * half_r - up * half_u,
        c - right * half_r - up * half_u,
    ]
    return np.array(local) @ T_world_box[:3, :3].T + T_world_box[:3, 3]


def facing_faces(
    T_world_box: np.ndarray, size: np.ndarray, centre: np.ndarray, p_world_camera: np.ndarray
) -> list[str]:
    """The faces of a box whose outer side the camera is not clearly behind (by more than CULL_MARGIN [m]).

    A cheap first cull, one transform per box: _draw's exact test then decides the rest, so the
    frames are the same as drawing every face."""
    p_box = (p_world_camera - T_world_box[:3, 3]) @ T_world_box[
        :3, :3
    ] - centre  # camera in the box frame
    half = size / 2.0
    return [
        face
        for face, (n, _) in FACES.items()
        if sum(n_i * p_i for n_i, p_i in zip(n, p_box)) - np.abs(n) @ half > -CULL_MARGIN
    ]


def packed(rgb: np.ndarray) -> np.ndarray:
    """An RGB uint8 image (h, w, 3) as (h, w) uint32 texels, bytes R, G, B, 0 in memory order."""
    rgba = np.zeros((*rgb.shape[:2], 4), dtype=np.uint8)
    rgba[..., :3] = rgb
    return rgba.view(np.uint32)[..., 0]


def texels(texture: np.ndarray, tu: np.ndarray, tv: np.ndarray) -> np.ndarray:
    """Colours (h, w, 3) uint8 of a packed texture (see packed) at texel coordinates tu, tv (h, w)
    [px], truncated and clamped into it: exact inside it (the visible pixels), arbitrary texels
    elsewhere.

    One flat gather of whole 4-byte texels over the window, a third of the cost of gathering
    3-byte rows, and cheaper than selecting the visible pixels first."""
    h_t, w_t = texture.shape
    with np.errstate(invalid="ignore"):  # NaN / far coordinates outside the face: clamped below
        cols, rows = tu.astype(np.intp), tv.astype(np.intp)
    np.clip(cols, 0, w_t - 1, out=cols)
    np.clip(rows, 0, h_t - 1, out=rows)
    rows *= w_t
    rows += cols  # the flat index
    rgba = np.take(texture.reshape(-1), rows).view(np.uint8).reshape(*tu.shape, 4)
    return cv2.cvtColor(rgba, cv2.COLOR_RGBA2RGB)


def row_spans(
    H: np.ndarray, u: np.ndarray, v: np.ndarray, size: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """Per row v (h,), the columns [first, stop) of u (w,, ascending) [px] whose texture coordinates
    (tu, tv) = H (u, v, 1) lie in [0, width) x [0, height) of size: the face's pixels.

    With H scaled so that its w > 0 on the face, 0 <= a/w < W is a >= 0 and W w - a > 0, four
    half-planes linear in u on each row: one bound per row and half-plane, not a test per pixel
    (and they imply w > 0, so the ray meets the face in front of the camera)."""
    first, stop = np.zeros(len(v), dtype=np.intp), np.full(len(v), len(u), dtype=np.intp)
    for row, extent in ((H[0], size[0]), (H[1], size[1])):
        for coefficients, strict in ((row, False), (extent * H[2] - row, True)):
            _tighten(first, stop, coefficients[0], coefficients[1] * v + coefficients[2], u, strict)
    return first, stop


def _tighten(first, stop, alpha: float, beta: np.ndarray, u: np.ndarray, strict: bool) -> None:
    """Narrow [first, stop) (h,) in place to the columns u (w,) with alpha u + beta >= 0 (> 0 if strict)."""
    if alpha == 0.0:
        stop[~((beta > 0) if strict else (beta >= 0))] = 0
    elif alpha > 0:
        np.maximum(
            first, np.searchsorted(u, -beta / alpha, "right" if strict else "left"), out=first
        )
    else:
        np.minimum(stop, np.searchsorted(u, -beta / alpha, "left" if strict else "right"), out=stop)


class Camera:
    """Renders the scene from T_world_camera (optical: z forward, x right, y down)."""

    def __init__(self, params: CameraParams, rng: np.random.Generator) -> None:
        self.params, self.rng = params, rng
        self.K = params.intrinsics().matrix()
        self.textures: dict[Path, np.ndarray] = {}  # loaded images, packed, owned here
        self.noise = NoiseBank(
            (params.height, params.width), params.rgb_noise, params.depth_noise, rng
        )
        self._u = np.arange(params.width) + 0.5  # pixel centres [px]
        self._v = np.arange(params.height) + 0.5
        self._scratch = _Scratch(params.height, params.width)  # per-frame work arrays, reused
        # Inward unit normals (4, 3) of the view pyramid's sides through the image borders
        p = params
        sides = np.array(
            [
                [p.fx, 0.0, p.cx],
                [-p.fx, 0.0, p.width - p.cx],
                [0.0, p.fy, p.cy],
                [0.0, -p.fy, p.height - p.cy],
            ],
            dtype=float,
        )
        self._frustum = sides / np.linalg.norm(sides, axis=1, keepdims=True)

    def texture(self, path: Path) -> np.ndarray:
        """The packed texels (h, w) uint32 of an RGB image file (see packed), loaded once."""
        if path not in self.textures:
            self.textures[path] = packed(np.asarray(Image.open(path).convert("RGB")))
        return self.textures[path]

    def render(self, T_world_camera: np.ndarray, scene, time: float, frame: str) -> RGBDImage:
        """One noisy RGB-D frame of the scene's fixtures and products."""
        rgb, depth = self._scratch.rgb, self._scratch.depth
        np.copyto(rgb, self._scratch.background)  # a copy: 100x the broadcast of BACKGROUND
        depth.fill(np.inf)
        T_camera_world = np.linalg.inv(T_world_camera)
        p_world_camera = T_world_camera[:3, 3]
        for box in self._boxes_in_view(T_camera_world, scene.boxes):
            size = np.asarray(box.size, dtype=float)
            for face in facing_faces(box.T_world_box, size, np.zeros(3), p_world_camera):
                self._draw(
                    rgb,
                    depth,
                    T_camera_world,
                    face_corners(box.T_world_box, size, np.zeros(3), face),
                    None,
                    FIXTURE_GREY * (0.75 + 0.25 * abs(FACES[face][0][2])),
                )
        for product in scene.products.values():
            size = box_size(product.config.geometry)
            centre = np.array([0, 0, size[2] / 2])
            if not self._in_view(T_camera_world, product.T_world_object, size, centre):
                continue
            for face in facing_faces(product.T_world_object, size, centre, p_world_camera):
                path = product.config.sim.textures.get(face)
                corners = face_corners(product.T_world_object, size, centre, face)
                self._draw(
                    rgb, depth, T_camera_world, corners, self.texture(path) if path else None, 128.0
                )
        return self._noisy(rgb, depth, time, frame)

    def _boxes_in_view(self, T_camera_world: np.ndarray, boxes: list) -> list:
        """The fixture boxes (centred on their frames) that _in_view keeps, tested all at once.

        Its numbers may round differently here; a box is culled only when its bounding sphere is
        off the image, so one at the edge of that test has no pixel either way."""
        if not boxes:
            return []
        centres = np.array([box.T_world_box[:3, 3] for box in boxes])  # (n, 3) [m]
        c = centres @ T_camera_world[:3, :3].T + T_camera_world[:3, 3]  # camera frame
        radius = np.linalg.norm(np.array([box.size for box in boxes], dtype=float), axis=1) / 2.0
        near = c[:, 2] + radius >= NEAR
        inside = np.all(c @ self._frustum.T >= -radius[:, None], axis=1)
        return [box for box, keep in zip(boxes, near & inside) if keep]

    def _in_view(self, T_camera_world, T_world_box, size, centre) -> bool:
        """Whether a box (size (3,) [m], centre (3,) in its frame) may reach the image: its bounding
        sphere is not wholly outside one side of the view pyramid or nearer than NEAR. A box culled
        here has no pixel to draw, so the frames are the same as drawing it (and cost a third)."""
        c = (
            T_camera_world[:3, :3] @ (T_world_box[:3, :3] @ centre + T_world_box[:3, 3])
            + T_camera_world[:3, 3]
        )
        radius = float(np.linalg.norm(size)) / 2.0
        return c[2] + radius >= NEAR and bool(np.all(self._frustum @ c >= -radius))

    def _draw(self, rgb, depth, T_camera_world, corners_world, texture, grey: float) -> None:
        """Warp one face into the image where it is nearer than the z-buffer."""
        corners = (
            corners_world @ T_camera_world[:3, :3].T + T_camera_world[:3, 3]
        )  # (4, 3) camera frame
        a, b = corners[1] - corners[0], corners[3] - corners[0]
        normal = np.array(
            [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        )
        # (normal points into the box: right x -up)
        if (
            np.any(corners[:, 2] < NEAR) or normal @ corners[0] <= 0.0
        ):  # behind, or seen from the back
            return
        image = corners @ self.K.T
        image = image[:, :2] / image[:, 2:]
        lo = np.clip(np.floor(image.min(0)).astype(int), 0, [self.params.width, self.params.height])
        hi = np.clip(np.ceil(image.max(0)).astype(int), 0, [self.params.width, self.params.height])
        if np.any(hi <= lo):
            return
        h_t, w_t = texture.shape[:2] if texture is not None else (2, 2)
        H = homography(image, np.array([[0, 0], [w_t, 0], [w_t, h_t], [0, h_t]], dtype=float))
        H = H * np.sign(
            H[2] @ np.append(image[0], 1.0)
        )  # w > 0 on the face (its corners are in front)
        first, stop = row_spans(H, self._u[lo[0] : hi[0]], self._v[lo[1] : hi[1]], (w_t, h_t))
        rows = np.flatnonzero(first < stop)
        if len(rows) == 0:
            return
        left, top, bottom = (
            first[rows].min(),
            rows[0],
            rows[-1] + 1,
        )  # the window shrunk to the spans
        lo, hi = lo + [left, top], lo + [stop[rows].max(), bottom]
        first, stop = first[top:bottom] - left, stop[top:bottom] - left
        u, v = (
            self._u[lo[0] : hi[0]],
            self._v[lo[1] : hi[1], None],
        )  # row and column of pixel centres
        visible = self._visible(
            normal @ corners[0], normal, u, v, first, stop, depth[lo[1] : hi[1], lo[0] : hi[0]]
        )
        image_window = rgb[lo[1] : hi[1], lo[0] : hi[0]]
        if texture is None:  # cv2's masked copy: 30x numpy's copyto through a broadcast mask
            paint = self._scratch.paint[: visible.shape[0], : visible.shape[1]]
            paint.fill(np.uint8(grey))
            cv2.copyTo(paint, visible.view(np.uint8), image_window)  # writes into the view
        else:
            tu, tv = self._texel_coordinates(H, u, v)
            cv2.copyTo(texels(texture, tu, tv), visible.view(np.uint8), image_window)

    def _visible(self, offset: float, normal, u, v, first, stop, window) -> np.ndarray:
        """Pixels (h, w) bool of the window inside the face (columns first..stop-1 of each row, (h,))
        and nearer than the z-buffer, whose depths [m] it takes. offset = n · corner [m]; u (w,),
        v (h, 1) pixel centres [px]. Every product is formed into the scratch arrays."""
        _, _, _, z, visible, test = self._scratch.window(window.shape)
        p = self.params  # ray through (u, v) is ((u - cx)/fx, (v - cy)/fy, 1): depth by ray-plane
        np.add(normal[0] / p.fx * (u - p.cx), normal[1] / p.fy * (v - p.cy) + normal[2], out=z)
        np.divide(
            float(offset), z, out=z
        )  # depth along the optical axis [m]; > 0 inside the face (w > 0 there)
        if first.max() == 0 and stop.min() == window.shape[1]:  # the face covers its window
            np.less(z, window, out=visible)
        else:
            columns = self._scratch.columns[: window.shape[1]]
            np.greater_equal(columns, first[:, None], out=visible)
            visible &= np.less(columns, stop[:, None], out=test)
            visible &= np.less(z, window, out=test)
        cv2.copyTo(z, visible.view(np.uint8), window)  # into the view: 8x np.copyto(where=)
        return visible

    def _texel_coordinates(self, H, u, v) -> tuple[np.ndarray, np.ndarray]:
        """Texture coordinates tu, tv (h, w) [px] of the window's pixel centres u (w,), v (h, 1)."""
        tu, tv, w_h = self._scratch.window((len(v), len(u)))[:3]
        # homogeneous texture coordinates, separably: each window's row is its u terms plus its
        # row's v term, which numpy adds as a scalar (faster than broadcasting a column)
        for out, row in ((w_h, H[2]), (tu, H[0]), (tv, H[1])):
            np.copyto(out, row[0] * u)
            np.add(out, row[1] * v + row[2], out=out)
        np.divide(tu, w_h, out=tu)
        np.divide(tv, w_h, out=tv)
        return tu, tv

    def _noisy(self, rgb: np.ndarray, depth: np.ndarray, time: float, frame: str) -> RGBDImage:
        noisy, d = self.noise.frame(self.rng, rgb, depth, self._scratch.finite)
        return RGBDImage(noisy, d, self.params.intrinsics(), frame, time)


class _Scratch:
    """Work arrays of one camera's frames, allocated once (fresh ones per face cost page faults)."""

    def __init__(self, height: int, width: int) -> None:
        self.rgb = np.empty((height, width, 3), dtype=np.uint8)
        self.background = np.empty((height, width, 3), dtype=np.uint8)
        self.background[:] = BACKGROUND
        self.paint = np.empty((height, width, 3), dtype=np.uint8)  # a face's plain colour
        self.depth = np.empty(
            (height, width), dtype=np.float32
        )  # z-buffer [m]; float32 as the frames' depth
        self.finite = np.empty((height, width), dtype=bool)
        self._float = np.empty((3, height, width))  # tu, tv, w_h of a face's window
        self._z = np.empty((height, width), dtype=np.float32)  # its depths [m]
        self._bool = np.empty((2, height, width), dtype=bool)  # visible, one test
        self.columns = np.arange(width)  # column indices of a window, compared with its row spans

    def window(self, shape: tuple[int, int]) -> tuple[np.ndarray, ...]:
        """tu, tv, w_h (float64), z (float32) and visible, test (bool) views of a window's shape (h, w)."""
        h, w = shape
        return (
            *(a[:h, :w] for a in self._float),
            self._z[:h, :w],
            *(a[:h, :w] for a in self._bool),
        )
