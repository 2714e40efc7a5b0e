"""``python -m ikteach``: the same command line as the ``ikteach`` console script."""

from .cli import main

if __name__ == "__main__":
    raise SystemExit(main())
