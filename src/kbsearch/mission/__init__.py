"""Missions: the executive and the strategies (planned, reactive, frontier)."""

from kbsearch.mission.executive import Mission, MissionConfig, run_mission

__all__ = ["Mission", "MissionConfig", "run_mission"]
