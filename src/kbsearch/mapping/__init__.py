"""Mapping from depth: a 3D voxel occupancy map and the 2D navigation grid."""

from kbsearch.mapping.voxels import FREE, OCCUPIED, UNKNOWN, VoxelMap

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "VoxelMap"]
