"""The NAO V6 description: what every part of zenoqi knows about the robot's body.

The parameter table (joints, limits, masses, frames, FSR geometry; ``table``), the motors'
torque and speed (``motors``), the named postures (``postures``), the MJCF generated from the
table (``mjcf``), the Pinocchio model built from it (``kinematic_model``) and the planar
geometry of support polygons (``geometry``). The simulator, ALMotion's controllers and the
DCM's backends import this package; it imports nothing of the simulator or the services.
"""
