"""Reading and writing motion-capture files (ASF, AMC, BVH) and the bundled humanoid.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
