"""Contingent planning: reading contingent PDDL, compiling it to classical PDDL, planners."""
