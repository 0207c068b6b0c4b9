"""kbsearch: knowledge-based object search for a wheeled robot with an RGB-D camera.

The package is built in floors. A module imports only from its own floor or
below, never from above, and packages on one floor do not import each other in
a cycle. ``tests/test_layers.py`` walks every import and holds the code to this.

0. ``errors``, ``files``, ``geometry``, ``resources``, ``plotting``, ``tolerances``: plain
   values, atomic files and where the data lives. No other kbsearch import.
1. ``robot`` (the robot's description, its camera model and the Robot protocol),
   ``shapes``, ``observations``: the domain's values. ``contingent``: a general
   contingent planner (reader, grounding, K(P) and worlds translations, Fast
   Downward, online and offline runs, plan trees); it works on any CLG problem
   and imports nothing of the robot, the KB or the world.
2. ``grid`` (A*, path lengths, flood fill, dilation), ``collision`` (the only fcl
   import), ``visibility`` (z-buffer), ``mapping`` (voxels), ``perception`` (the
   only cv2 import), ``world`` (scenarios and the simulator: the only mujoco
   import). The world knows nothing of inspection, the KB or the oracle.
3. ``kb``: the gateway to SWI-Prolog (the only pyswip import), the callbacks
   Prolog calls, the typed queries and the belief facade.
4. ``search`` (inspection points, the search problem as a contingent problem,
   tours, plan cost, one planning round), ``loading`` (a scenario opened into
   the KB).
5. ``mission``: the executive, the strategies, the mission's records and output
   folder, its pictures.
6. ``experiment`` (benchmarks, sweeps, results files, the oracle, the scenario
   generator, reports and figures), ``owl`` (the only rdflib import), ``cli``,
   ``doctor``.
"""

__version__ = "0.1.0"

#: The floors above, lowest first: (floor, top-level modules and packages).
FLOORS = (
    (0, ("errors", "files", "geometry", "resources", "plotting", "tolerances")),
    (1, ("robot", "shapes", "observations", "contingent")),
    (2, ("grid", "collision", "visibility", "mapping", "perception", "world")),
    (3, ("kb",)),
    (4, ("search", "loading")),
    (5, ("mission",)),
    (6, ("experiment", "owl", "cli", "doctor", "__main__")),
)
