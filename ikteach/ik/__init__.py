"""Inverse kinematics: update rules, the solve loop, stop rules, batch solving, line search, CCD.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
