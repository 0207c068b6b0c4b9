"""Every tolerance of the belief and the search, in one table: what it means, its unit.

"The same face" means four things in kbsearch, each with its own distance,
and they are kept apart on purpose, as each compares something else:

- ``SEEN_AS_TOKEN_M`` (0.3 m): a face the camera reports, against the centre
  of the face a plan's observation looks for (and, for the record only,
  against the true target's faces). Perception's centre of a face seen in
  part can be half a face off.
- ``seen_face_distance`` (0.25 m, in the KB): a face that a scene predicts the
  camera must see whole, against the centres of the faces seen in that view.
- ``SAME_TOKEN_FACE_M`` (0.15 m): the face of two candidate objects, both from
  the KB's own poses, when deciding whether they show the same face.
- ``SAME_OBSERVED_FACE_M`` (0.08 m): two complete sightings, centre and size,
  when counting how often one face was unexplained.

The KB's options (``KB``) are the defaults of kb/prolog/belief.pl, and a
mission's belief configures the KB from this table; a test holds the two to
the same values. Lengths are metres, angles radians.
"""

#: The KB's options of the belief (kb_belief:belief_option/1), by name.
KB = {
    "size_tolerance": 0.05,  # m, observed against shape face sides
    "residual_tolerance": 0.04,  # m, RMS of the corner fit
    "upright_tolerance": 0.2,  # rad, tilt of the fitted object
    "floor_tolerance": 0.08,  # m, height of the fitted object frame
    "free_space_limit": 0.25,  # share of a candidate the map saw free
    "same_position": 0.12,  # m, two poses are the same pose
    "same_yaw": 0.26,  # rad (15 degrees)
    "aoi_margin": 0.1,  # m
    "contradiction_tolerance": 0.05,  # m, off a shape face's plane; in from its edges
    "seen_face_distance": 0.25,  # m, a predicted face counts as seen this near
    "view_range": 4.5,  # m, the camera's depth range (visibility.in_view_cone's)
}

#: m kept between the robot's footprint and what the map holds, wherever a path is planned
NAVIGATION_MARGIN_M = 0.04

SEEN_AS_TOKEN_M = 0.3
SAME_TOKEN_FACE_M = 0.15
SAME_OBSERVED_FACE_M = 0.08
#: a target candidate this far from every one a round knew is news: the round ends
NEW_CANDIDATE_M = 0.3
