"""The object catalogue: graspable objects with mass, friction, fragility and named parts.

One YAML per object under ``omnidex_drake/objects/specs/<name>.yaml``, next to its SDF under
``models/objects/``. The SDF is the physics source (inertia, contact properties); the spec
repeats mass and friction for the stages that reason about the object without a plant (a test
checks the two agree), and adds what an SDF cannot say: the paper's category, a fragility limit
and the named parts (``mug/handle``, ``bottle/cap``...) that prompts and evaluation target.

Frame convention: the object frame O has its origin at the centre of the object's footprint on
the support surface in its upright resting pose, +z up, so an object rests on a table whose top
is at height h when p_WO.z = h.
"""

import dataclasses as dc
from functools import cache
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed

from omnidex_drake.paths import resolve_uri

SPEC_DIR = Path(__file__).resolve().parent / "specs"

CATEGORIES = (
    "handle",
    "spray",
    "liquid_container",
    "packaged_food",
    "cylinder",
    "shaft",
    "fragile",
    "user",
)
"""Object categories of the paper's semantic-grasping tasks ("user": a user's own mesh)."""


@dc.dataclass(kw_only=True)
class ObjectPart:
    """A named part of an object, made of some of its collision geometries."""

    # Part name, unique within the object ("handle", "cap", "body"...).
    name: str = ""
    # Names of the SDF <collision> elements that make up the part.
    geometries: list[str] = dc.field(default_factory=list)
    # What the part is, in words (used in prompts).
    description: str = ""


@dc.dataclass(kw_only=True)
class ObjectSpec:
    """One object of the catalogue."""

    # Catalogue name ("mug", "bottle"...).
    name: str = ""
    # One of CATEGORIES.
    category: str = ""
    # A sentence describing the object and the sources of its numbers.
    description: str = ""
    # package://omnidex/... URI of the SDF.
    model: str = ""
    # The SDF link that is the object's body.
    body: str = ""
    # Mass (kg); must equal the SDF's <mass>.
    mass_kg: float = 0.0
    # Coulomb friction coefficient of the object's surface; must equal the SDF's mu_dynamic.
    friction: float = 0.0
    # Largest contact force (N) the object survives; None if it is not fragile.
    fragility_limit_N: float | None = None
    # Rotational symmetry about O's z axis: "none", "continuous" (a body of revolution) or
    # "n-fold:<n>".
    symmetry: str = "none"
    # Named parts; together they cover every collision geometry of the body.
    parts: list[ObjectPart] = dc.field(default_factory=list)

    def part(self, name: str) -> ObjectPart:
        for p in self.parts:
            if p.name == name:
                return p
        raise KeyError(
            f"object {self.name!r} has no part {name!r}; parts: {[p.name for p in self.parts]}"
        )

    def validate(self) -> None:
        """Checks the spec's internal consistency; raises ValueError naming the problem."""
        problems = []
        for field in ("name", "model", "body"):
            if not getattr(self, field):
                problems.append(f"{field} is required")
        if self.category not in CATEGORIES:
            problems.append(f"category {self.category!r} is not one of {list(CATEGORIES)}")
        if self.mass_kg <= 0:
            problems.append("mass_kg must be positive")
        if self.friction <= 0:
            problems.append("friction must be positive")
        if self.fragility_limit_N is not None and self.fragility_limit_N <= 0:
            problems.append("fragility_limit_N must be positive when given")
        if not (
            self.symmetry in ("none", "continuous")
            or (self.symmetry.startswith("n-fold:") and self.symmetry[7:].isdigit())
        ):
            problems.append(f"symmetry {self.symmetry!r} is not none, continuous or n-fold:<n>")
        names = [p.name for p in self.parts]
        if not names:
            problems.append("at least one part is required")
        if len(set(names)) != len(names):
            problems.append(f"part names repeat: {names}")
        if problems:
            raise ValueError(f"object spec {self.name!r} is invalid: " + "; ".join(problems))


def available_objects() -> list[str]:
    """Names of the objects in the catalogue, sorted."""
    return sorted(p.stem for p in SPEC_DIR.glob("*.yaml"))


@cache
def _load_spec_file(path: str) -> ObjectSpec:
    spec = yaml_load_typed(schema=ObjectSpec, filename=path)
    spec.validate()
    resolve_uri(spec.model)
    return spec


def load_object_spec(name: str) -> ObjectSpec:
    """Loads the catalogue entry ``name`` (see ``available_objects()``), or the spec file at
    the path ``name`` (``….yaml``, e.g. a user's mesh made by ``objects.user_mesh``).

    Raises:
        ValueError: for an unknown object name (the message lists the known ones).
        FileNotFoundError: for a spec path that does not exist.
    """
    if name.endswith(".yaml"):
        path = Path(name).expanduser()
        if not path.is_file():
            raise FileNotFoundError(f"object spec file {name!r} does not exist")
        return _load_spec_file(str(path.resolve()))
    known = available_objects()
    if name not in known:
        raise ValueError(f"unknown object {name!r}; known objects: {known}")
    return _load_spec_file(str(SPEC_DIR / f"{name}.yaml"))
