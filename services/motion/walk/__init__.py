"""ALMotion's walk: ZMP preview control (``lipm``) on footsteps (``engine``), leg IK
(``legik``), servo load compensation (``compliance``), sensor odometry (``odometry``), and the
part of ALMotion that runs it on the cycle (``controller``)."""
