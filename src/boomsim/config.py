"""The validated, frozen input tree of a flight: TOML in, dict out.

SI inside; a non-SI number carries its unit in its name (``_deg``, ``_hz``) and is converted by
the accessors (``Throw.spin_radps`` …). Unknown keys, wrong types and out-of-range values raise
:class:`ConfigError`, whose message names the dotted key, the value and the allowed range.

The public contract (issue 4) is the set of keys below; ``default_config()`` is the paper's
typical boomerang and throw with the paper's own assumptions (docs/reference-boomerangs.md §1,
k0 = kα = −1, lift at the quarter chord, trimmed) — the *paper-reproduction setting*.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import (
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from boomsim._config_boomerang import DERIVED_KEYS, AddedMass, Arm, Boomerang
from boomsim._config_node import _Node
from boomsim._config_run import Model, Solver
from boomsim._config_text import (
    MAX_DEPTH,
    MAX_NUMBER_DIGITS,
    ConfigError,
    check_depth,
    format_errors,
    kind_of,
    loads_json,
    loads_toml,
    parse_value,
    short_repr,
)

__all__ = [
    "DERIVED_KEYS",
    "MAX_DEPTH",
    "MAX_NUMBER_DIGITS",
    "AddedMass",
    "Air",
    "Arm",
    "Boomerang",
    "Config",
    "ConfigError",
    "Model",
    "Section",
    "Solver",
    "Throw",
    "check_depth",
    "config_from_dict",
    "default_config",
    "dump_toml",
    "load_config",
    "loads_json",
    "loads_toml",
    "override",
    "parse_value",
]


class Section(_Node):
    """The blade section: constants directly (any finite k), or a named section and polar source."""

    mode: Literal["auto", "constants", "polars"] = Field(
        "auto",
        description="auto: the paper model uses the constants, the 6-DOF model the polars of "
        "`name` (default: the standard section)",
    )
    name: str | None = Field(None, description="section preset or .dat file (boomsim airfoil)")
    source: str | None = Field(None, description="polar source: thin, neuralfoil, xfoil, FILE.csv")
    cl0_plus: float = Field(
        0.4,
        ge=-3.0,
        le=3.0,
        description="Cl0+ at zero disc incidence (forward flow)",
        allow_inf_nan=False,
    )
    cla_plus_per_rad: float = Field(
        5.5, ge=0.0, le=10.0, description="Clα+ forward lift slope [1/rad]", allow_inf_nan=False
    )
    k0: float = Field(-1.0, ge=-10.0, le=10.0, description="k0 = Cl0−/Cl0+", allow_inf_nan=False)
    k_alpha: float = Field(
        -1.0, ge=-10.0, le=10.0, description="kα = Clα−/Clα+", allow_inf_nan=False
    )
    cd0: float = Field(
        0.03, ge=0.0, le=2.0, description="profile drag coefficient Cd0", allow_inf_nan=False
    )
    reynolds: Literal["element", "launch"] = Field(
        "element",
        description="6-DOF polars: each element's own Re (log-Re interpolation) or the launch Re",
    )
    pitching_moment: bool = Field(True, description="6-DOF: the polar's section moment cm")
    in_plane_lift: bool = Field(
        True, description="6-DOF linear constants: keep the in-plane part of the lift"
    )

    @model_validator(mode="after")
    def _source_needs_name(self) -> Section:
        if self.source is not None and self.name is None:
            raise ValueError("section.source needs section.name (a section to compute polars of)")
        return self

    def of_arm(self, arm_section: str | None) -> tuple[str, str | None]:
        """``(name, source)`` of the section an arm flies whose ``section`` key is
        ``arm_section`` (docs/planform.md, "Per-arm sections").

        None, or this section's own ``name`` or ``source``: this section (name default
        ``"standard"``). A ``.csv`` path: that polar table. Any other name (a preset, ``nacaMPTT``
        or a ``.dat`` path): that section, its polars from this section's ``source`` unless that
        is a polar table of its own (then the default source).
        """
        own = (self.name or "standard", self.source)
        if arm_section is None or arm_section in (self.name, self.source):
            return own
        if arm_section.lower().endswith(".csv"):
            return arm_section, arm_section
        table = self.source is not None and self.source.lower().endswith(".csv")
        return arm_section, None if table else self.source


class Air(_Node):
    """The atmosphere."""

    density_kgpm3: float = Field(
        1.225, gt=0.0, le=2.0, description="ρ [kg/m³]", allow_inf_nan=False
    )
    viscosity_pas: float = Field(
        1.81e-5, gt=0.0, le=1e-3, description="μ [Pa s]", allow_inf_nan=False
    )
    gravity_mps2: float = Field(9.81, gt=0.0, le=30.0, description="g [m/s²]", allow_inf_nan=False)
    wind_mps: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="constant wind (x, y, z) in the earth frame [m/s]"
    )
    wind_profile_mps: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="power-law wind at the reference height [m/s]"
    )
    wind_reference_height_m: float = Field(10.0, gt=0.0, le=100.0, allow_inf_nan=False)
    wind_profile_exponent: float = Field(1.0 / 7.0, ge=0.0, le=1.0, allow_inf_nan=False)

    @field_validator("wind_mps", "wind_profile_mps", mode="before")
    @classmethod
    def _three_components(cls, value: Any) -> Any:
        if not isinstance(value, list | tuple) or len(value) != 3:
            got = f"{len(value)} component(s)" if isinstance(value, list | tuple) else "not a list"
            raise ValueError(
                f"needs 3 components [x, y, z] in m/s, got {got} (write it as [3, 0, 0]: "
                "--set 'air.wind_mps=[3,0,0]', in TOML wind_mps = [3.0, 0.0, 0.0])"
            )
        return value

    @model_validator(mode="after")
    def _finite_wind(self) -> Air:
        for key in ("wind_mps", "wind_profile_mps"):
            values = getattr(self, key)
            if not all(math.isfinite(v) and abs(v) <= 40.0 for v in values):
                raise ValueError(f"air.{key} = {list(values)}: each component in [-40, 40] m/s")
        return self


class Throw(_Node):
    """Launch conditions (right-handed unless ``handedness = "left"``)."""

    speed_mps: float = Field(
        20.0, ge=0.1, le=60.0, description="launch speed V [m/s]", allow_inf_nan=False
    )
    spin_hz: float = Field(10.0, gt=0.0, le=60.0, description="spin [rev/s]", allow_inf_nan=False)
    launch_angle_deg: float = Field(
        75.0,
        gt=0.0,
        lt=180.0,
        description="θ at release: spin axis from vertical [deg]",
        allow_inf_nan=False,
    )
    heading_deg: float = Field(
        0.0, ge=-360.0, le=360.0, description="initial heading from x [deg]", allow_inf_nan=False
    )
    elevation_deg: float = Field(
        0.0,
        ge=-45.0,
        le=60.0,
        description="velocity above the horizon [deg] (6-DOF)",
        allow_inf_nan=False,
    )
    disc_aoa_deg: float = Field(
        0.0,
        ge=-30.0,
        le=30.0,
        description="disc angle of attack at release [deg] (6-DOF)",
        allow_inf_nan=False,
    )
    handedness: Literal["right", "left"] = "right"
    release_height_m: float = Field(
        1.5,
        gt=0.0,
        le=20.0,
        description="height of the release above the ground [m]",
        allow_inf_nan=False,
    )

    @property
    def spin_radps(self) -> float:
        return 2.0 * math.pi * self.spin_hz

    @property
    def theta_rad(self) -> float:
        return math.radians(self.launch_angle_deg)

    @property
    def heading_rad(self) -> float:
        return math.radians(self.heading_deg)


class Config(_Node):
    """A whole flight: boomerang, section, air, throw, model, solver."""

    boomerang: Boomerang = Boomerang()
    section: Section = Section()
    air: Air = Air()
    throw: Throw = Throw()
    model: Model = Model()
    solver: Solver = Solver()

    def arm_sections(self) -> tuple[tuple[str, str | None], ...]:
        """``(name, source)`` of the section each arm of ``boomerang.arms`` flies (``()``
        without arms; :meth:`Section.of_arm`)."""
        return tuple(self.section.of_arm(arm.section) for arm in self.boomerang.arms or ())

    def own_section_arms(self) -> tuple[int, ...]:
        """Indices of the arms whose ``section`` differs from ``[section]``."""
        own = self.section.of_arm(None)
        return tuple(i for i, key in enumerate(self.arm_sections()) if key != own)

    @model_validator(mode="after")
    def _arm_sections(self) -> Config:
        # The linear constants are one set for the whole boomerang (docs/planform.md).
        if self.section.mode == "constants":
            for i in self.own_section_arms():
                section = self.boomerang.arms[i].section  # type: ignore[index]
                raise ValueError(
                    f"boomerang.arms[{i}].section = {section!r} with section.mode = "
                    "'constants': the linear constants are one section for the whole boomerang "
                    "(leave the arm's section out, or use section.mode = 'auto' or 'polars')"
                )
        return self

    def to_dict(self) -> dict[str, Any]:
        """Nested plain dict with the TOML's structure (None values and derived keys left out).

        With ``boomerang.arms`` or ``boomerang.preset`` the paper model's keys that follow from
        the planform (:data:`DERIVED_KEYS`, and the mass and thickness of a preset) are left
        out, so that the dict validates again and derives them again.
        """
        exclude = {"boomerang": set(self.boomerang.derived_keys())}
        data = self.model_dump(mode="json", exclude_none=True, exclude=exclude)
        for arm in data["boomerang"].get("arms", []):
            for key in [k for k, v in arm.items() if v is None]:
                del arm[key]
        return data


# ---------------------------------------------------------------------------------------------
# Construction, errors, overrides


def config_from_dict(data: dict[str, Any] | None = None) -> Config:
    """Validate a nested dict (the TOML's structure; missing keys take the defaults).

    Raises
    ------
    ConfigError
        For anything but a valid tree: the message names the key, the value and the range.
    """
    if data is not None and not isinstance(data, dict):
        raise ConfigError(
            f"config: expected a table of tables ({', '.join(Config.model_fields)}), "
            f"got {kind_of(data)}"
        )
    check_depth(data or {})
    try:
        return Config.model_validate(data or {})
    except ValidationError as exc:
        brief = format_errors(exc, Config, once=True)
        raise ConfigError(format_errors(exc, Config), brief) from None


def default_config() -> Config:
    """The paper's typical boomerang and throw, in the paper-reproduction setting."""
    return Config()


#: Largest config file read [bytes] (64 outline rings of 20,000 vertices fit).
MAX_CONFIG_BYTES = 32_000_000


def load_config(path: str | Path) -> Config:
    """Read and validate a TOML config file (``.json``: a JSON file of the same tree)."""
    from boomsim._io import read_bounded_text

    path = Path(path)
    text = read_bounded_text(path, limit=MAX_CONFIG_BYTES, what="config file", error=ConfigError)
    if path.suffix.lower() == ".json":
        data = loads_json(text, str(path))
    else:
        data = loads_toml(text, str(path))
    return config_from_dict(data)


def dump_toml(config: Config) -> str:
    """The config as TOML text (round-trips through :func:`load_config`), its arrays inline
    (:func:`boomsim._toml.toml_text`: an outline is a few dozen lines, not one a number)."""
    from boomsim._toml import toml_text

    return toml_text(config.to_dict())


def override(config: Config, changes: dict[str, Any]) -> Config:
    """A new validated config with ``{"dotted.key": value}`` changes applied.

    Setting ``boomerang.preset`` or ``boomerang.arms`` replaces the planform: the base config's
    :data:`PLANFORM_KEYS` are dropped (keys set in the same ``changes`` still apply).

    Raises
    ------
    TypeError
        When ``config`` is not a :class:`Config` or ``changes`` is not a dict of str keys.
    ConfigError
        When a key is not ``<table>.<key>`` or a value is invalid.
    """
    if not isinstance(config, Config):
        raise TypeError(f"override: config must be a boomsim Config, got {type(config).__name__}")
    if not isinstance(changes, dict):
        raise TypeError(
            f"override: changes must be a dict {{'table.key': value}}, got {type(changes).__name__}"
        )
    # a numpy vector (a wind of np.array([1.0, 0, 0])) as the list it holds
    changes = {k: v.tolist() if isinstance(v, np.ndarray) else v for k, v in changes.items()}
    fast = _override_nodes(config, changes)
    if fast is not None:
        return fast
    data = config.to_dict()
    if "boomerang.preset" in changes or "boomerang.arms" in changes:
        old = data.get("boomerang", {})
        data["boomerang"] = {k: v for k, v in old.items() if k not in PLANFORM_KEYS}
    for dotted, value in changes.items():
        if not isinstance(dotted, str):
            raise TypeError(f"override: keys of changes must be str, got {short_repr(dotted)}")
        parts = dotted.split(".")
        if len(parts) != 2 or parts[0] not in Config.model_fields:
            tables = ", ".join(Config.model_fields)
            raise ConfigError(
                f"{short_repr(dotted)}: keys are <table>.<key> with table one of {tables}"
            )
        table, key = parts
        data.setdefault(table, {})[key] = value
    return config_from_dict(data)


#: Tables that no validator outside their own node reads (``Config._arm_sections`` reads
#: ``section`` and ``boomerang``): a change to these alone is validated on its own node.
SELF_CONTAINED_TABLES = ("throw", "solver", "air", "model")


def _override_nodes(config: Config, changes: dict[str, Any]) -> Config | None:
    """:func:`override` for changes to :data:`SELF_CONTAINED_TABLES` only: the changed nodes
    validated alone and the others shared with ``config`` (what a study of throws does, many
    times: the whole tree's validation cost more than the flight's set-up). ``None`` where the
    full path must answer: another table, a malformed key, or a value that does not validate
    (the full path names it with its table).

    The result equals the full path's (tested): the node is validated from the same dict that
    :meth:`Config.to_dict` gives it.
    """
    by_table: dict[str, dict[str, Any]] = {}
    for dotted, value in changes.items():
        if not isinstance(dotted, str):
            return None
        parts = dotted.split(".")
        if len(parts) != 2 or parts[0] not in SELF_CONTAINED_TABLES:
            return None
        by_table.setdefault(parts[0], {})[parts[1]] = value
    update = {}
    for table, values in by_table.items():
        node = getattr(config, table)
        data = node.model_dump(mode="json", exclude_none=True)
        data.update(values)
        try:
            update[table] = type(node).model_validate(data)
        except ValidationError:
            return None
    return config.model_copy(update=update)


#: ``boomerang`` keys that describe the planform: setting ``preset`` or ``arms`` with
#: :func:`override` drops those of the base config (a new planform replaces the old one).
PLANFORM_KEYS = (
    *DERIVED_KEYS,
    "mass_kg",
    "thickness_m",
    "preset",
    "arms",
    "com_m",
    "inertia_kgm2",
    "inertia_z_kgm2",
    "inertia_x_kgm2",
    "outline_m",
    "masses",
    "description",
)
