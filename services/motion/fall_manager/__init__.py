"""The fall manager of the patent (ES2454554T3): ALMotion's reflex against falls.

Read in this order: ``kinematics`` (Pinocchio FK and CoM on the measured angles), ``support``
(foot contacts, the first polygon, the extremities within h0 of the ground that make the
*virtual* polygon, the IMU-corrected CoM projection), ``detectors`` (the virtual-polygon
detector, the prior-art and tilt baselines, the reflex by direction ``sectors``), and
``pipeline`` (one cycle of all of it, pure: frame values in, decisions and commands out).
"""
