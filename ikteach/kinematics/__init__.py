"""Forward kinematics, chains and Jacobians.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
