"""``python -m gearsvg`` and the ``gearsvg`` script: the command line, :func:`gearsvg.cli.main`.

Start-up makes tens of thousands of objects (click's, gearsvg's) and no garbage cycles worth
collecting, and each collection on the way would walk them all again: so the collector is
paused before click is imported, and :func:`gearsvg.cli.main` freezes what start-up made and
resumes the collector once the command is found (a long batch still collects its garbage).
"""

import gc


def run() -> None:
    """The ``gearsvg`` console script."""
    gc.disable()
    from gearsvg.cli import main

    main(collector_paused=True)


if __name__ == "__main__":
    run()
