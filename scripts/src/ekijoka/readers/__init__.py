"""Readers of what runs write: LIGGGHTS dumps, OpenFOAM fields, particle output, the reference folder."""
