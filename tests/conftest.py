"""Shared test options: ``--update-goldens`` rewrites samples/ from the current code, and the
hypothesis profiles of tests/test_properties.py."""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

# Bounded and reproducible: the same examples on every run and machine (derandomize), no
# example database, no deadline (one drawn gear can take a second).  GEARSVG_HYPOTHESIS=explore
# draws fresh random cases, many more of them, to hunt for new failures.
settings.register_profile(
    "ci",
    max_examples=40,
    deadline=None,
    derandomize=True,
    database=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large],
)
settings.register_profile(
    "explore",
    parent=settings.get_profile("ci"),
    max_examples=int(os.environ.get("GEARSVG_EXAMPLES", "1000")),
    derandomize=False,
)
settings.load_profile(os.environ.get("GEARSVG_HYPOTHESIS", "ci"))


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--update-goldens",
        action="store_true",
        default=False,
        help="rewrite the golden files in samples/ instead of comparing with them",
    )


@pytest.fixture
def update_goldens(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--update-goldens"))
