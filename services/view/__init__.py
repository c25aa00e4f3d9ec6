"""The live view: the robot, its support polygons and its fall manager in a browser.

``body`` poses the simulator's geometry from a frame (pure), ``scene`` says what is logged to
Rerun, ``sources`` feeds it from a running stack or a DCM recording, ``server`` serves Rerun's
web viewer, ``process`` starts ``zenoqi view`` as a child process, ``browser`` drives a headless
Chromium (the test and the README's screenshot), ``cli`` is ``zenoqi view``.
"""
