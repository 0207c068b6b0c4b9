"""Perception from RGB-D: coloured rectangular faces. The only code that imports cv2."""

from kbsearch.perception.faces import FaceDetector

__all__ = ["FaceDetector"]
