"""kbsearch: knowledge-based object search for a wheeled robot with an RGB-D camera."""

__version__ = "0.1.0"
