"""Keys a search may vary, checked against the config's schema, and a safe way to set them.

A key is a dotted config key ``table.key`` (``throw.spin_hz``, ``boomerang.mass_kg``) or a key
of one entry of a list table of the boomerang: ``boomerang.arms[1].coning_deg`` (the second arm),
``boomerang.arms[*].tip_pitch_deg`` (every arm alike), ``boomerang.masses[0].mass_kg``.

:func:`boomsim.override` only knows ``table.key``: an arm is one entry of the ``boomerang.arms``
list, so ``boomerang.arms[0].coning_deg`` is three parts, not two. :func:`changes_for` turns
such keys into the whole ``boomerang`` table of a copy — every arm (a preset's arms written out),
the mass, thickness and added masses kept — so that the case is still ``override(base,
changes)`` and runs on every backend; :func:`set_keys` applies them. ``optimize`` and ``sweep``
take the same keys (:func:`check_any_key`, :func:`key_spec`).
"""

from __future__ import annotations

import math
import re
import typing
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

import annotated_types
import numpy as np

from boomsim._config_boomerang import AddedMass, Arm
from boomsim._config_text import short_repr
from boomsim._format import ITEMS
from boomsim.config import Config, ConfigError, override
from boomsim.studies._study import check_key

__all__ = [
    "KeySpec",
    "changes_for",
    "check_any_key",
    "check_overlaps",
    "is_real",
    "key_spec",
    "set_keys",
    "value_of",
]

#: The list tables of ``boomerang`` whose entries' keys may be set, and their entry's schema.
_LISTS: dict[str, Any] = {"arms": Arm, "masses": AddedMass}


_LIST_KEY = re.compile(r"^boomerang\.(\w+)\[\s*(\*|\d+)\s*\]\.(\w+)$")
#: Names a maker may reach for, and the key boomsim calls them.
_ALIASES = {
    "dihedral_deg": "dihedral is coning_deg here (tip toward the upper side)",
    "twist_deg": "twist is set by tip_pitch_deg (against root_pitch_deg)",
}


@dataclass(frozen=True)
class KeySpec:
    """One varied key: where it lives and the range its schema allows.

    Attributes
    ----------
    key : str
        As given (``boomerang.arms[*].coning_deg``).
    table, name : str
        The config table (``boomerang``) and the key's own name (``coning_deg``).
    entries : str or None
        ``"arms"`` or ``"masses"`` for a key of a list table's entries, else None.
    index : int or None
        The entry (0-based), or None for every entry (``[*]``) or a plain key.
    integer : bool
        A whole-number key (``boomerang.blades``).
    low, high : float
        The schema's bounds (``-inf``/``inf`` when open).
    low_open, high_open : bool
        Whether the bound itself is excluded (``gt`` rather than ``ge``).
    text : bool
        A key whose value is not a number (an arm's ``section``; only :func:`set_keys` sets
        one): set as given, for its schema to check.
    """

    key: str
    table: str
    name: str
    entries: str | None = None
    index: int | None = None
    integer: bool = False
    low: float = -math.inf
    high: float = math.inf
    low_open: bool = False
    high_open: bool = False
    text: bool = False

    @property
    def shown(self) -> str:
        """The key as a message names it: an arm also as the tables number it (arm 1 is
        ``arms[0]``)."""
        if self.entries == "arms" and self.index is not None:
            return f"{self.key} (arm {self.index + 1})"
        return self.key

    def allowed(self) -> str:
        """The allowed range as text: ``[-45, 45]``, ``(0, 1]``."""
        lo = "(" if self.low_open or math.isinf(self.low) else "["
        hi = ")" if self.high_open or math.isinf(self.high) else "]"
        return f"{lo}{self.low:g}, {self.high:g}{hi}"

    def outside(self, value: Any) -> Any:
        """Whether ``value`` lies outside the schema's range (NaN does); elementwise for an
        array of values."""
        below = (value < self.low) | (self.low_open & (value == self.low))
        above = (value > self.high) | (self.high_open & (value == self.high))
        return below | above | np.isnan(value)

    def check_range(self, low: float, high: float, shown: str) -> None:
        """A ConfigError naming the key unless ``low < high`` lies within the schema's range."""
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise ConfigError(f"{shown}: need finite LO < HI (got {low:g}:{high:g})")
        if self.outside(low) or self.outside(high):
            raise ConfigError(f"{shown}: {self.shown} allows {self.allowed()}")


def is_real(value: Any) -> bool:
    """A real number (Python's or numpy's), not a bool: what a key to vary or set takes."""
    return isinstance(value, int | float | np.integer | np.floating) and not isinstance(
        value, bool | np.bool_
    )


def _numeric(annotation: Any) -> str | None:
    """``"float"``, ``"int"`` or None (not a number: a text, a switch, a vector such as
    ``air.wind_mps``) for a field's annotation."""
    if typing.get_origin(annotation) in (tuple, list, dict, set):
        return None
    kinds = {annotation, *typing.get_args(annotation)}
    if bool in kinds:
        return None
    if float in kinds:
        return "float"
    if int in kinds:
        return "int"
    return None


def _spec(
    key: str, table: str, name: str, field: Any, entries=None, index=None, numbers=True
) -> KeySpec:
    kind = _numeric(field.annotation)
    if kind is None and not numbers:  # a text key set as it is (its schema checks the value)
        return KeySpec(key, table, name, entries, index, text=True)
    if kind is None:
        raise ConfigError(f"{key}: not a number to vary ({field.description or 'text or list'})")
    low, high, low_open, high_open = -math.inf, math.inf, False, False
    for item in field.metadata:
        if isinstance(item, annotated_types.Gt):
            low, low_open = float(item.gt), True  # type: ignore[arg-type]
        elif isinstance(item, annotated_types.Ge):
            low = float(item.ge)  # type: ignore[arg-type]
        elif isinstance(item, annotated_types.Lt):
            high, high_open = float(item.lt), True  # type: ignore[arg-type]
        elif isinstance(item, annotated_types.Le):
            high = float(item.le)  # type: ignore[arg-type]
    return KeySpec(key, table, name, entries, index, kind == "int", low, high, low_open, high_open)


def _entries(config: Config, entries: str) -> list[dict[str, Any]]:
    return list(expanded_boomerang(config).get(entries) or [])


def key_spec(key: str, config: Config, *, numbers: bool = True) -> KeySpec:
    """The :class:`KeySpec` of ``key`` in ``config``, or a ConfigError naming what is allowed.

    ``numbers=False`` (:func:`set_keys`): an entry key whose value is text (an arm's
    ``section``) is allowed too, its value left to the schema; a plain key is a number either
    way (text keys are set with :func:`boomsim.override`).

    Raises
    ------
    ConfigError
        An unknown table, key, list or arm field; an entry index the config does not have; a
        key that is not a number (a section name), unless ``numbers`` is False.
    """
    if not isinstance(key, str) or not key.strip():
        raise ConfigError(f"{key!r}: a key is table.key or boomerang.arms[I].key")
    key = key.strip()
    match = _LIST_KEY.match(key)
    if match:
        entries, index, name = match.groups()
        return _list_spec(key, config, entries, index, name, numbers=numbers)
    if "[" in key:
        head = key.split("[", 1)[0]
        if head not in {f"boomerang.{name}" for name in _LISTS}:
            check_key(key)  # an unknown table or key ("[bold]x", "throw.[/x]") is named as such
        raise ConfigError(
            f"{key}: an entry key is boomerang.arms[I].key or boomerang.arms[*].key "
            "(I from 0; * is every arm)"
        )
    table, name = check_key(key).split(".")
    fields = Config.model_fields[table].annotation.model_fields  # type: ignore[union-attr]
    check_derived(key, config)
    if table == "boomerang" and name in _LISTS:
        raise ConfigError(
            f"{key}: vary one key of its entries, e.g. boomerang.{name}[0].KEY or "
            f"boomerang.{name}[*].KEY"
        )
    return _spec(key, table, name, fields[name])  # a plain text key goes through override


def flown_spec(spec: KeySpec, config: Config) -> KeySpec:
    """``spec`` with the range ``config``'s model flies: the paper's level flight needs a launch
    angle below 90° (``models.paper``, Eq. 21), inside the schema's (0, 180)."""
    if config.model.name == "paper" and spec.key == "throw.launch_angle_deg":
        return replace(spec, high=min(spec.high, 90.0), high_open=True)
    return spec


def check_derived(key: str, config: Config) -> None:
    """A ConfigError when ``key`` is a paper-model key that ``config``'s arms or preset derive
    (``boomerang.radius_m`` of a preset): every case varying it would be refused."""
    from boomsim._config_boomerang import DERIVED_KEYS

    table, _, name = key.partition(".")
    b = config.boomerang
    if table != "boomerang" or name not in DERIVED_KEYS or (b.arms is None and b.preset is None):
        return
    source = f"preset {b.preset}" if b.preset is not None else "arms"
    raise ConfigError(
        f"{key}: follows from the boomerang's {source} (the paper model's blades, radius_m, "
        "chord_m and pitch_deg do); vary the arms' keys instead, e.g. boomerang.arms[*].length_m"
    )


def check_any_key(key: str) -> str:
    """``key`` if it names a config key — ``table.key`` (:func:`~boomsim.studies._study.
    check_key`) or an entry key ``boomerang.arms[I].key`` / ``[*]`` whose list and key exist —
    else a ConfigError naming it. Whether the config has entry ``I`` is :func:`key_spec`'s
    check (it needs the config)."""
    if not isinstance(key, str):
        raise ConfigError(f"{key!r}: a key is table.key or boomerang.arms[I].key")
    match = _LIST_KEY.match(key.strip())
    if match is None:
        if "[" in key:
            raise ConfigError(
                f"{key}: an entry key is boomerang.arms[I].key or boomerang.arms[*].key "
                "(I from 0; * is every arm)"
            )
        return check_key(key)
    entries, _, name = match.groups()
    _entry_field(key, entries, name)
    return key


def _entry_field(key: str, entries: str, name: str) -> Any:
    """The schema field ``name`` of an entry of ``boomerang.<entries>``, or a ConfigError."""
    if entries not in _LISTS:
        raise ConfigError(
            f"{key}: boomerang.{entries} is not a list of entries (allowed: arms, masses)"
        )
    fields = _LISTS[entries].model_fields
    if name not in fields:
        hint = f"; {_ALIASES[name]}" if name in _ALIASES else ""
        raise ConfigError(
            f"{key}: unknown key of boomerang.{entries} (allowed: {', '.join(fields)}{hint})"
        )
    return fields[name]


def _list_spec(
    key: str, config: Config, entries: str, index: str, name: str, numbers: bool = True
) -> KeySpec:
    field = _entry_field(key, entries, name)
    have = len(_entries(config, entries))
    if have == 0:
        where = (
            "boomerang.arms or boomerang.preset" if entries == "arms" else "[[boomerang.masses]]"
        )
        raise ConfigError(f"{key}: the config has no boomerang.{entries} (give them: {where})")
    at = None if index == "*" else int(index)
    if at is not None and at >= have:
        raise ConfigError(
            f"{key} ({ITEMS[entries]} {at + 1}): the config has {have} {entries} "
            f"(index 0 to {have - 1}, or * for all)"
        )
    return _spec(key, "boomerang", name, field, entries, at, numbers)


def expanded_boomerang(config: Config) -> dict[str, Any]:
    """The ``boomerang`` table of ``config`` with a preset written out as its arms, mass,
    thickness and description (a copy; the config's own keys kept).

    A sport preset's drawn outline is left out: it draws the preset as it is, and the table is
    written out to change its arms (a study's keys, advise's bends), which the outline would not
    follow (the review of 2026-12-25: a sweep of the arms' length drew the 208 mm outline).
    """
    data = config.to_dict()["boomerang"]
    if config.boomerang.preset is None:
        return data
    from boomsim.geometry.planform import preset_table

    table = {k: v for k, v in preset_table(config.boomerang.preset).items() if k != "outline_m"}
    table.update({k: v for k, v in data.items() if k != "preset"})
    return table


def value_of(config: Config, spec: KeySpec) -> float | None:
    """The value ``config`` gives the key of ``spec`` (each key's unit), or None where it gives
    none: a key left unset, or ``[*]`` over entries whose values differ. An entry's key left out
    takes its schema default, and an arm's tip chord or tip pitch left out is its root's."""
    if spec.entries is None:
        value = getattr(getattr(config, spec.table), spec.name)
        return float(value) if is_real(value) else None
    schema = _LISTS[spec.entries]
    rows = _entries(config, spec.entries)
    values = set()
    for row in rows if spec.index is None else [rows[spec.index]]:
        entry = schema.model_validate(row)
        values.add(entry.value(spec.name) if isinstance(entry, Arm) else getattr(entry, spec.name))
    value = values.pop() if len(values) == 1 else None
    return float(value) if value is not None and is_real(value) else None


def check_overlaps(specs: Mapping[str, KeySpec]) -> None:
    """A ConfigError when two keys set the same entry's key: ``boomerang.arms[*].coning_deg``
    beside ``boomerang.arms[0].coning_deg`` (which would win depends on their order), or one
    entry written two ways (``arms[0]``, ``arms[ 0 ]``)."""
    seen: dict[tuple[str, str], list[KeySpec]] = {}
    for spec in specs.values():
        if spec.entries is None:
            continue
        for other in seen.setdefault((spec.entries, spec.name), []):
            if None in (spec.index, other.index) or spec.index == other.index:
                raise ConfigError(
                    f"{other.key} and {spec.key} set the same {ITEMS[spec.entries]}'s "
                    f"{spec.name}: give one of them (which would win depends on their order)"
                )
        seen[(spec.entries, spec.name)].append(spec)


def changes_for(config: Config, values: Mapping[str, Any], specs: Mapping[str, KeySpec]) -> dict:
    """The ``override`` changes that set ``values`` (keyed like ``specs``) on ``config``.

    Plain keys pass through. Entry keys become the whole ``boomerang`` table (every arm, the
    mass, the thickness, the added masses) with only the named entries' keys changed: setting
    the arms replaces the planform in :func:`boomsim.override`, so nothing of it may be left out.
    """
    plain: dict[str, Any] = {}
    listed: list[tuple[KeySpec, Any]] = []
    for key, value in values.items():
        spec = specs[key]
        if spec.text:
            pass  # as given: the schema names a bad one
        elif not is_real(value):
            raise ConfigError(f"{spec.shown} = {short_repr(value)}: expected a number")
        else:
            value = round(value) if spec.integer else float(value)
        if spec.entries is None:
            plain[key] = value
        else:
            listed.append((spec, value))
    if not listed:
        return plain
    table = expanded_boomerang(config)
    for entries in {str(spec.entries) for spec, _ in listed}:
        table[entries] = [dict(entry) for entry in table[entries]]
    for spec, value in listed:
        rows = table[str(spec.entries)]
        for i in range(len(rows)) if spec.index is None else (spec.index,):
            rows[i][spec.name] = value
    changes = {f"boomerang.{k}": v for k, v in table.items()}
    changes.update(plain)
    return changes


def set_keys(config: Config, values: Mapping[str, Any]) -> Config:
    """A copy of ``config`` with ``values`` set; keys as in the module docstring.

    >>> set_keys(config, {"boomerang.arms[1].coning_deg": 3.0})  # bend arm 2's tip up 3°

    Raises
    ------
    ConfigError
        A bad key (naming it and what is allowed) or a value its schema refuses.
    """
    if not isinstance(config, Config):
        raise TypeError(f"set_keys: config must be a boomsim Config, got {type(config).__name__}")
    specs = {key: key_spec(key, config, numbers=False) for key in values}
    check_overlaps(specs)
    return override(config, changes_for(config, values, specs))
