"""Case builders: cases written in Python (box, vof, advection, hard), clones of the shipped cases, method presets."""
