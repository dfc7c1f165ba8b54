"""`dacrt compare` (placeholder until dacrt.compare lands)."""
