import os
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parents[2]
MAPS = ROOT / "maps"


@pytest.fixture(scope="session")
def maps_dir() -> Path:
    return MAPS


def pytest_configure(config):
    os.environ.setdefault("MPLBACKEND", "Agg")
