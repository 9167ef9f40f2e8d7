import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("LIBMATCH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLE = SOURCE_DIR / "data" / "example"
BIN_DIR = pathlib.Path(os.environ.get("LIBMATCH_BIN_DIR", SOURCE_DIR / "build" / "bin"))


def program(name):
    """Path of one of the command-line programs; skips the test when it was not built."""
    path = BIN_DIR / name
    if not path.exists():
        pytest.skip(f"{path} not built (LIBMATCH_BUILD_APPS=OFF?)")
    return str(path)


@pytest.fixture(scope="session")
def spot():
    import libmatch
    return libmatch.read_mesh(str(EXAMPLE / "spot.obj"))


@pytest.fixture(scope="session")
def spot_deformed():
    import libmatch
    return libmatch.read_mesh(str(EXAMPLE / "spot_deformed.obj"))
