"""Drawing: matplotlib skeleton artists, animations, plots and the interactive panel.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
