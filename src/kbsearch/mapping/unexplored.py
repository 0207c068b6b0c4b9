"""Where the target could stand unseen: the map's unexplored floor, in regions.

A floor cell could be the centre of the target when the camera has seen
nothing free below the target's top within the target's inscribed radius:
the target would fill that disc, so a ray that passed through it shows the
target is not there (a voxel counts only where it lies wholly inside the
disc: one on the target's side may be free in its outer part). The disc must
lie in the AoI, and outside every object the belief is sure of. What the
camera saw occupied below the target's top does not rule the target out (it
may be the target, seen too little to be known); what it saw occupied above
the top, in the disc, does: something taller than the target stands there (a
container, a wall; nothing stands on an object). Nor can the target stand in
floor closed in by such things where the camera has seen nothing free: the
inside of a container whose sides were seen. Occlusion is in the map
already: a voxel behind an object stays unknown. The hiding cells are
grouped into square regions of the floor, each with its area: the prior of
the target's place is uniform per unit of that area.
"""

from dataclasses import dataclass

import numpy as np

from kbsearch.grid import closed_in, dilate
from kbsearch.mapping.voxels import OCCUPIED, VoxelMap
from kbsearch.shapes import Shape, inside_boxes

REGION_M = 1.0  # the side of a region of unexplored floor


@dataclass(frozen=True)
class UnexploredRegion:
    """The hiding cells of one square of the floor."""

    centre: tuple[float, float]  # the mean of its hiding cells' centres (m)
    area: float  # of its hiding cells (m^2)


def hiding_cells(voxels: VoxelMap, target: Shape, known_boxes=()) -> np.ndarray:
    """(nx, ny) bool: the floor cells where the centre of ``target``'s footprint could be,
    by what the camera has seen free.

    Args:
        known_boxes: the :func:`kbsearch.shapes.posed_boxes` of objects known to stand
            where they are; the target is not inside them.
    """
    lo, hi = target.bounds()
    res = voxels.resolution
    disc = float(np.min(hi[:2] - lo[:2])) / 2  # the radius of the disc the target fills
    # A free voxel rules the target out only where it lies wholly inside that disc: one
    # on the target's side may be free in its outer part.
    radius = max(0.0, disc - res / np.sqrt(2))
    top = max(2, int(np.ceil(hi[2] / res)))
    layers = slice(1, top)  # layer 0 holds the floor
    states = voxels.states()
    occupied = states[:, :, layers] == OCCUPIED
    free = ((voxels.passes[:, :, layers] > 0) & ~occupied).any(axis=2)  # rays with a depth
    # Seen above the target's top, a voxel to spare: not what the bumper felt, low and
    # marked where the robot bumped (it may close a gap the camera sees through).
    above = slice(top + 1, None)
    taller = ((states[:, :, above] == OCCUPIED) & ~voxels.felt[:, :, above]).any(axis=2)
    hiding = ~dilate(free | taller, radius / res)
    hiding &= ~closed_in(taller, free)
    x = (np.arange(hiding.shape[0]) + 0.5) * res  # the disc must lie in the AoI
    y = (np.arange(hiding.shape[1]) + 0.5) * res
    hiding[(x < disc) | (x > voxels.aoi[0] - disc), :] = False
    hiding[:, (y < disc) | (y > voxels.aoi[1] - disc)] = False
    if known_boxes and hiding.any():
        cells = np.argwhere(hiding)
        points = np.column_stack([(cells + 0.5) * res, np.full(len(cells), 1.5 * res)])
        inside = inside_boxes(points, known_boxes)
        hiding[tuple(cells[inside].T)] = False
    return hiding


def _squares(hiding: np.ndarray, resolution: float, side: float):
    """The hiding cells (K, 2), their squares' indices (S, 2), each cell's square (K,)
    and each square's count of cells (S,)."""
    cells = np.argwhere(hiding)
    square = np.floor((cells + 0.5) * resolution / side).astype(np.int64).reshape(-1, 2)
    # By x, then y: one number per square, which sorts as the pair does (and fast).
    across = int(square[:, 1].max()) + 1 if len(square) else 1
    flat, which, counts = np.unique(
        square[:, 0] * across + square[:, 1], return_inverse=True, return_counts=True
    )
    keys = np.column_stack([flat // across, flat % across])
    return cells, keys, which.ravel(), counts


def unexplored_regions(
    hiding: np.ndarray, resolution: float, side: float = REGION_M
) -> list[UnexploredRegion]:
    """The :func:`hiding_cells` grouped by squares of ``side`` metres, in the order of the
    squares (by x, then y); squares with no hiding cell are left out."""
    cells, keys, which, counts = _squares(hiding, resolution, side)
    centres = (cells + 0.5) * resolution
    sums = np.column_stack([np.bincount(which, centres[:, i], len(keys)) for i in (0, 1)])
    means = sums / counts[:, None]
    return [
        UnexploredRegion((float(mx), float(my)), float(n * resolution * resolution))
        for (mx, my), n in zip(means, counts, strict=True)
    ]


def cell_density(hiding: np.ndarray, regions, resolution: float, side: float = REGION_M):
    """(nx, ny): the probability that the target's centre is in each hiding cell, each
    region's weight shared evenly among its cells.

    Args:
        regions: (x, y, weight) of each region, x and y within its square.
    """
    density = np.zeros(hiding.shape)
    cells, keys, which, counts = _squares(hiding, resolution, side)
    index = {(int(a), int(b)): i for i, (a, b) in enumerate(keys)}
    weight = np.zeros(len(keys))
    for x, y, w in regions:
        i = index.get((int(np.floor(x / side)), int(np.floor(y / side))))
        if i is not None:
            weight[i] += w
    density[tuple(cells.T)] = (weight / counts)[which]
    return density
