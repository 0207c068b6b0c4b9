"""The numerics Prolog calls: registered as foreign predicates in ``kb_callbacks``.

Each function here takes pyswip terms and unifies its output arguments; it
never queries Prolog. The gateway wraps each one so that an exception is
recorded and raised in Python after the query instead of being swallowed.
The Prolog wrappers with their documentation are in kb/prolog/callbacks.pl.
"""

import numpy as np

from kbsearch.geometry import rigid_fit


def py_pose_fit(model, observed, pose_out, residual_out) -> bool:
    """Fit a rigid pose by SVD; unify [X,Y,Z,QW,QX,QY,QZ] and the RMS residual (m)."""
    fit = rigid_fit(np.asarray(model, dtype=float), np.asarray(observed, dtype=float))
    pose_out.unify([float(v) for v in (*fit.pose.position, *fit.pose.quaternion)])
    residual_out.unify(float(fit.residual))
    return True


#: name -> (function, arity), as registered in module kb_callbacks.
CALLBACKS = {
    "py_pose_fit": (py_pose_fit, 4),
}
