"""A general contingent planner, usable alone on any CLG problem.

Reading and writing contingent PDDL (:mod:`reader`, :mod:`writer`), grounding,
the K(P) translation of the K-replanner and its one-copy-per-world variant for
effects on hidden atoms (:mod:`translation`, :mod:`worlds`), Fast Downward's
SAS format (:mod:`sas`), the planner back ends (:mod:`planners`), online runs
and offline plan trees (:mod:`online`, :mod:`plantree`, :mod:`solve`),
executing plans in hidden states (:mod:`execution`) and problems of six
families made at any size (:mod:`families`). It imports nothing of the robot,
the KB or the world.
"""
