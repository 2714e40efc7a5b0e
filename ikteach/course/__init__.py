"""The course's setup (which files, which chain, which target) and its exercise checkers.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
