"""Where the project's model files are, and a Drake ``Parser`` that can resolve them.

All models live under ``models/`` with a ``package.xml`` naming the ROS-style package
``omnidex``, so model files refer to each other as ``package://omnidex/...``. In a source
checkout (or an editable install) that is the top-level ``models/`` folder; a wheel carries
the same folder inside the package as ``omnidex_drake/models`` (see ``pyproject.toml``).
Nothing here touches ``package://drake_models``, which needs the network.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant

PACKAGE_NAME = "omnidex"
"""The name in ``models/package.xml``: model URIs read ``package://omnidex/<path>``."""


@cache
def models_dir() -> Path:
    """Returns the folder holding ``package.xml`` and the project's models."""
    here = Path(__file__).resolve().parent
    for candidate in (here / "models", here.parent / "models"):
        if (candidate / "package.xml").is_file():
            return candidate
    raise FileNotFoundError(
        f"omnidex-drake's models were not found: neither {here / 'models'} nor "
        f"{here.parent / 'models'} holds a package.xml. Reinstall the package (pip install .) "
        "or run from a source checkout."
    )


def resolve_uri(uri: str) -> Path:
    """Maps a ``package://omnidex/...`` or ``file://`` URI (or a plain path) to a file on disk.

    Raises:
        FileNotFoundError: if the file does not exist.
        ValueError: if the URI names a package other than ``omnidex``.
    """
    prefix = f"package://{PACKAGE_NAME}/"
    if uri.startswith(prefix):
        path = models_dir() / uri[len(prefix) :]
    elif uri.startswith("package://"):
        raise ValueError(
            f"model URI {uri!r} names a package other than {PACKAGE_NAME!r}; only the "
            "project's own models can be resolved offline"
        )
    elif uri.startswith("file://"):
        path = Path(uri[len("file://") :])
    else:
        path = Path(uri).expanduser()
    if not path.is_file():
        raise FileNotFoundError(f"model file {uri!r} does not exist (looked at {path})")
    return path


def configure_parser(parser: Parser) -> Parser:
    """Adds the project's ``package.xml`` to ``parser``'s package map and returns it."""
    package_map = parser.package_map()
    if not package_map.Contains(PACKAGE_NAME):
        package_map.AddPackageXml(str(models_dir() / "package.xml"))
    return parser


def make_parser(plant: MultibodyPlant) -> Parser:
    """Returns a ``Parser`` for ``plant`` that resolves ``package://omnidex/...``."""
    return configure_parser(Parser(plant))
