"""Skeletons, poses and rotations: the data model every other layer uses.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
