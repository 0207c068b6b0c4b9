"""Find the coloured rectangular faces in one RGB-D frame.

1. Classify saturated pixels to the nearest palette hue (HSV tolerates the
   lighting); grey containers, walls and the floor are unsaturated.
2. Cut each colour's mask at depth discontinuities and split it into
   connected regions.
3. Back-project each region with the depth and fit a plane by RANSAC, so
   noise and stray pixels do not tilt it; pixels off that plane form a
   second face (two faces of one colour that touch at an edge).
4. Fit a rectangle in the plane: a vertical face has a vertical edge, a
   horizontal one takes the minimum-area rectangle.
5. Mark the face complete only when all four edges were seen: inside the
   image, within the camera's range at both ends (a face running nearer than
   0.5 m has no depth there), at most 80 degrees from the normal, near
   enough and square enough on that one pixel spans at most 2.5 cm of each
   side (half the KB's size tolerance: farther or more grazing, a side's
   length is off by more than the tolerance one time in ten), and not
   against something nearer and in front of the face's plane (the floor and a
   coplanar neighbour hide nothing). Strips thinner than 12 cm are not
   complete: where two colours meet, the blend makes a thin strip of a third
   hue.

All geometry is in the world frame (metres); pixels follow OpenCV.
"""

from dataclasses import dataclass

import cv2
import numpy as np

from kbsearch.observations import ObservedFace
from kbsearch.robot import RGBDFrame
from kbsearch.tolerances import KB


@dataclass(frozen=True)
class DetectorSettings:
    min_saturation: int = 90  # of 255
    min_value: int = 40  # of 255
    hue_tolerance_deg: float = 11.0
    min_pixels: int = 40
    depth_edge: float = 0.05  # m between neighbouring pixels that cuts a region, times 1 + z^2
    ransac_iterations: int = 48
    plane_tolerance: float = 0.012  # m, plus three sigma of the depth noise
    min_inlier_share: float = 0.5
    border: int = 1  # px: a region this close to the image border is cut by it
    edge_probe: int = 3  # px outside an edge where occlusion is checked
    occluder_margin: float = 0.05  # m: nearer than the face by this much hides it
    coplanar: float = 0.02  # m: ... unless this near the face's plane: then it lies beside it
    max_invalid_share: float = 0.03  # of a region's pixels without depth: cut by the range
    floor_height: float = 0.03  # m: points this low are floor, which occludes nothing
    max_view_angle_deg: float = 80.0  # beyond this from the normal, edges are unreliable
    min_range: float = 0.5  # m of depth: the camera's; nearer pixels have none
    max_range: float = 4.5  # m of depth: the camera's; farther pixels have none
    near_margin: float = 0.05  # m: a corner this near the minimum range may be cut by it
    range_margin: float = 0.15  # m: a corner this near the maximum range may be cut by it
    min_complete_side: float = 0.12  # m: thinner strips are colour fringes at an edge
    #: m of face one pixel spans along a side, at most, for the face to be complete: half
    #: the KB's size tolerance, so each side is measured to within two pixels
    max_pixel_footprint: float = KB["size_tolerance"] / 2


def _hex_hue(hex_rgb: str) -> float:
    rgb = np.array([[[int(hex_rgb[i : i + 2], 16) for i in (1, 3, 5)]]], np.uint8)
    return float(cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV_FULL)[0, 0, 0]) * 360.0 / 256.0


class FaceDetector:
    """Detect palette-coloured rectangles in RGB-D frames."""

    def __init__(
        self,
        palette: dict[str, str],
        rng: np.random.Generator,
        settings: DetectorSettings = DetectorSettings(),
        depth_sigma=None,
    ):
        self.names = sorted(palette)
        self.rng = rng
        self.settings = settings
        hues = np.array([_hex_hue(palette[n]) for n in self.names])
        byte_hues = np.arange(256) * (360.0 / 256.0)
        diff = np.abs(byte_hues[:, None] - hues[None, :])
        diff = np.minimum(diff, 360.0 - diff)
        #: hue byte -> nearest palette index, or -1 when none is within the tolerance
        self._hue_table = np.where(
            diff.min(axis=1) <= settings.hue_tolerance_deg, diff.argmin(axis=1), -1
        ).astype(np.int16)
        self.depth_sigma = depth_sigma or (lambda z: 0.0012 + 0.0019 * (z - 0.4) ** 2)

    # ---- the pipeline ------------------------------------------------------------

    def detect(self, frame: RGBDFrame) -> list[ObservedFace]:
        """Return every palette face found in ``frame``; never raises on odd frames."""
        labels = self.colour_labels(frame.rgb)
        depth = np.where(np.isfinite(frame.depth), frame.depth, np.nan).astype(np.float32)
        edges = self.depth_edges(depth)
        faces = []
        for index, name in enumerate(self.names):
            mask = ((labels == index) & ~edges).astype(np.uint8)
            if mask.sum() < self.settings.min_pixels:
                continue
            count, regions, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=4)
            for region in range(1, count):
                if stats[region, cv2.CC_STAT_AREA] < self.settings.min_pixels:
                    continue
                left, top, width, height = stats[region, :4]
                box = regions[top : top + height, left : left + width]
                vs, us = np.nonzero(box == region)  # in the image's order, as from the whole
                faces += self.region_faces(frame, depth, (vs + top, us + left), name)
        return faces

    def colour_labels(self, rgb: np.ndarray) -> np.ndarray:
        """Return (H, W) palette indices, -1 where a pixel is no palette colour."""
        hsv = cv2.cvtColor(np.ascontiguousarray(rgb, dtype=np.uint8), cv2.COLOR_RGB2HSV_FULL)
        labels = self._hue_table[hsv[..., 0]]
        dull = (hsv[..., 1] < self.settings.min_saturation) | (
            hsv[..., 2] < self.settings.min_value
        )
        labels[dull] = -1
        return labels

    def depth_edges(self, depth: np.ndarray) -> np.ndarray:
        """Pixels where depth jumps to a neighbour (or is missing beside valid depth)."""
        filled = np.nan_to_num(depth, nan=100.0)
        # A surface seen at a grazing angle changes depth by about z^2 / (f h) per
        # pixel, so the jump that cuts grows with depth.
        limit = self.settings.depth_edge * (1.0 + np.nan_to_num(depth, nan=0.0) ** 2)
        jump = np.zeros(depth.shape, bool)
        dx = np.abs(np.diff(filled, axis=1)) > np.minimum(limit[:, 1:], limit[:, :-1])
        dy = np.abs(np.diff(filled, axis=0)) > np.minimum(limit[1:, :], limit[:-1, :])
        jump[:, 1:] |= dx
        jump[:, :-1] |= dx
        jump[1:, :] |= dy
        jump[:-1, :] |= dy
        return jump

    def region_faces(
        self, frame: RGBDFrame, depth: np.ndarray, pixels, colour: str
    ) -> list[ObservedFace]:
        """Fit up to two planar rectangles to one colour region, its ``pixels`` (rows,
        columns) in the image's order."""
        vs, us = pixels
        z = depth[vs, us]
        valid = np.isfinite(z)
        invalid_share = 1.0 - valid.mean()
        if valid.sum() < self.settings.min_pixels:
            return []
        us, vs = us[valid], vs[valid]
        points = self.back_project(frame, us, vs, z[valid])
        out = []
        for _ in range(2):
            if len(points) < self.settings.min_pixels:
                break
            distance = float(np.median(np.linalg.norm(points - frame.camera.position, axis=1)))
            plane = self.fit_plane(points, distance)
            if plane is None:
                break
            normal, offset, inliers = plane
            if inliers.mean() < self.settings.min_inlier_share and out:
                break
            own = (vs[inliers], us[inliers])
            face = self.rectangle(frame, depth, points[inliers], normal, colour, invalid_share, own)
            if face is not None:
                out.append(face)
            points, us, vs = points[~inliers], us[~inliers], vs[~inliers]
        return out

    # ---- geometry ------------------------------------------------------------------

    @staticmethod
    def back_project(frame: RGBDFrame, us, vs, z) -> np.ndarray:
        k = frame.intrinsics
        cam = np.stack([(us + 0.5 - k.cx) * z / k.fx, (vs + 0.5 - k.cy) * z / k.fy, z], axis=1)
        return frame.camera.apply(cam)

    def fit_plane(self, points: np.ndarray, distance: float):
        """Fit a plane by RANSAC, refined by SVD on its inliers.

        Args:
            points: (N, 3) world points.
            distance: their typical distance from the camera (m), which sets
                the inlier tolerance through the depth noise.

        Returns:
            (unit normal n, offset d with n.x = d, inlier mask), or None.
        """
        n = len(points)
        if n < 3:
            return None
        centre = points.mean(axis=0)
        spread = np.median(np.linalg.norm(points - centre, axis=1))
        tolerance = self.settings.plane_tolerance + 3 * float(self.depth_sigma(distance))
        picks = self.rng.integers(0, n, size=(self.settings.ransac_iterations, 3))
        a, b, c = points[picks[:, 0]], points[picks[:, 1]], points[picks[:, 2]]
        normals = np.cross(b - a, c - a)
        lengths = np.linalg.norm(normals, axis=1)
        good = lengths > 1e-3 * max(spread, 1e-3) ** 2
        if not good.any():
            return None
        normals = normals[good] / lengths[good, None]
        offsets = np.einsum("ij,ij->i", normals, a[good])
        distances = np.abs(points @ normals.T - offsets)  # (n, k)
        scores = (distances < tolerance).sum(axis=0)
        best = int(scores.argmax())
        inliers = distances[:, best] < tolerance
        for _ in range(2):  # refine on the inliers
            q = points[inliers]
            mean = q.mean(axis=0)
            normal = np.linalg.svd(q - mean, full_matrices=False)[2][2]
            offset = float(normal @ mean)
            inliers = np.abs(points @ normal - offset) < tolerance
        return normal, offset, inliers

    def rectangle(
        self, frame: RGBDFrame, depth, points, normal, colour, invalid_share, pixels
    ) -> ObservedFace | None:
        eye = frame.camera.position
        centre = points.mean(axis=0)
        if np.dot(normal, eye - centre) < 0:
            normal = -normal  # towards the camera
        up = np.array([0.0, 0.0, 1.0])
        if abs(normal[2]) < 0.7:  # a vertical face: one edge is vertical
            normal = normal - normal[2] * up
            normal /= np.linalg.norm(normal)
            e1 = np.cross(up, normal)  # horizontal, to the right as seen from the camera
            e2 = up
        else:  # a horizontal face: the minimum-area rectangle gives the axes
            normal = up * np.sign(normal[2])
            flat = (points - centre)[:, :2].astype(np.float32)
            (_, _), (_, _), angle = cv2.minAreaRect(flat)
            t = np.radians(angle)
            e1 = np.array([np.cos(t), np.sin(t), 0.0])
            e2 = np.cross(normal, e1)
        local = np.stack([(points - centre) @ e1, (points - centre) @ e2], axis=1)
        lo, hi = np.percentile(local, 0.5, axis=0), np.percentile(local, 99.5, axis=0)
        distance = float(np.linalg.norm(eye - centre))
        half_pixel = 0.5 * distance / frame.intrinsics.fx
        lo, hi = lo - half_pixel, hi + half_pixel
        if (hi - lo).min() < 0.03:
            return None
        middle = centre + e1 * (lo[0] + hi[0]) / 2 + e2 * (lo[1] + hi[1]) / 2
        a, b = (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2
        corners = np.array(
            [
                middle - a * e1 - b * e2,
                middle + a * e1 - b * e2,
                middle + a * e1 + b * e2,
                middle - a * e1 + b * e2,
            ]
        )
        ray = (middle - eye) / max(np.linalg.norm(middle - eye), 1e-9)
        facing = -np.dot(normal, ray)
        # what one pixel spans of the face along each side: d / (f sin(side, ray))
        slant = np.sqrt(np.maximum(1.0 - np.array([e1 @ ray, e2 @ ray]) ** 2, 1e-9))
        footprint = distance / (frame.intrinsics.fx * slant)
        complete = bool(
            invalid_share <= self.settings.max_invalid_share
            and min(a, b) * 2 >= self.settings.min_complete_side
            and facing >= np.cos(np.radians(self.settings.max_view_angle_deg))
            and footprint.max() <= self.settings.max_pixel_footprint
            and self.edges_seen(frame, depth, corners, normal, pixels)
        )
        return ObservedFace(
            colour,
            corners,
            normal,
            float(2 * a),
            float(2 * b),
            bool(complete),
            frame.camera,
            frame.time,
        )

    def edges_seen(self, frame: RGBDFrame, depth, corners: np.ndarray, normal, pixels) -> bool:
        """Whether all four edges lie in the image, as do the face's ``pixels`` (rows,
        columns), and against nothing nearer.

        Nearer means in front of the face's plane: a surface in that plane (a
        neighbouring face of another colour, seen at a grazing angle) hides
        nothing, and nor does the floor.
        """
        k = frame.intrinsics
        world_to_cam = np.linalg.inv(frame.camera.matrix())
        cam = corners @ world_to_cam[:3, :3].T + world_to_cam[:3, 3]
        if (cam[:, 2] < self.settings.min_range + self.settings.near_margin).any():
            return False  # an edge may lie too near for depth, as on a face below the camera
        if (cam[:, 2] > self.settings.max_range - self.settings.range_margin).any():
            return False  # an edge may lie beyond the range, where no depth is
        uv = cam[:, :2] / cam[:, 2:] * [k.fx, k.fy] + [k.cx, k.cy]
        b = self.settings.border
        if (uv < b).any() or (uv[:, 0] > k.width - b).any() or (uv[:, 1] > k.height - b).any():
            return False
        ys, xs = pixels
        if xs.min() < b or ys.min() < b or xs.max() >= k.width - b or ys.max() >= k.height - b:
            return False
        centre_uv = uv.mean(axis=0)
        for i in range(4):
            p, q = uv[i], uv[(i + 1) % 4]
            zp, zq = cam[i, 2], cam[(i + 1) % 4, 2]
            for t in np.linspace(0.1, 0.9, 9):
                point = p + t * (q - p)
                outward = point - centre_uv
                outward /= max(np.linalg.norm(outward), 1e-9)
                u, v = (point + outward * self.settings.edge_probe).astype(int)
                if not (0 <= u < k.width and 0 <= v < k.height):
                    return False
                seen = depth[v, u]
                expected = zp + t * (zq - zp)
                if np.isfinite(seen) and seen < expected - self.settings.occluder_margin:
                    point = self.back_project(
                        frame, np.array([u]), np.array([v]), np.array([seen])
                    )[0]
                    in_front = np.dot(normal, point - corners[0]) > self.settings.coplanar
                    if in_front and point[2] > self.settings.floor_height:
                        return False
        return True
