"""ALMotion: joint control, postures and the fall manager (patent claims 1-14)."""
