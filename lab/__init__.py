"""Offline tools that play moves on the simulator (the keyframe search and its specs, the
transitions' filmstrips): they may import both the simulator and the services, and nothing a
service runs imports them."""
