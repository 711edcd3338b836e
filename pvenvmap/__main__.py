"""``python -m pvenvmap``: the ``pvenvmap`` command."""

from pvenvmap.tools.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
