"""Config text parsed safely (depth- and number-bounded TOML and JSON), and config errors as
one line.

Nothing here knows the config's keys (that is :mod:`boomsim.config`); this module only makes
sure that no text — a file, a ``--set`` value, a request body — reaches recursive code (the
parsers' own, pydantic's, ``repr``) nested deeper than :data:`MAX_DEPTH`, with a key that is
not text, or with a number no config can mean (more than :data:`MAX_NUMBER_DIGITS` digits, which
Python cannot even turn back into text past 4,300; a float literal that overflows to infinity;
JSON's ``NaN``/``Infinity``), and that every failure is a :class:`ConfigError` naming where the
text came from — the dotted key of a bad number (``throw.speed_mps = 1111…1111 (5000 digits):
...``).
"""

from __future__ import annotations

import codecs
import json
import math
import re
import tomllib
import typing
from reprlib import repr as reprlib_repr
from typing import Any

from pydantic import BaseModel, ValidationError

__all__ = [
    "MAX_DEPTH",
    "MAX_NUMBER_DIGITS",
    "ConfigError",
    "check_depth",
    "first_repeated",
    "format_errors",
    "kind_of",
    "loads_json",
    "loads_toml",
    "parse_value",
    "short_repr",
    "split_list",
]


class ConfigError(ValueError):
    """An invalid configuration; the message names the key, the value and the allowed range.

    ``brief``: the same message for a one-line display, a fault repeated in several entries
    said once (:func:`format_errors`' ``once``); the message itself keeps one part per key, for
    the web API's per-field details.
    """

    def __init__(self, message: str = "", brief: str | None = None) -> None:
        super().__init__(message)
        self.brief = brief if brief is not None else message


#: Deepest nesting a config tree may have (tables, arrays, inline tables). A config is 3 deep
#: (``air.wind_mps[0]``); the bound stops a hostile file before any recursive code sees it.
MAX_DEPTH = 16

#: Most digits a number of a config text may have (a float carries 17 significant digits; 100
#: leaves room for any honest literal). Python reads no int of more than 4,300 digits from text
#: (``sys.get_int_max_str_digits``), and a longer number is never meant.
MAX_NUMBER_DIGITS = 100
#: The largest seed of every study and command, [0, SEED_MAX]: 32 bits, what SciPy's optimisers
#: and NumPy's legacy generators take (``optimize``, ``advise``), so that one range holds for all.
SEED_MAX = 2**32 - 1
_MAX_INT_BITS = math.ceil(MAX_NUMBER_DIGITS * math.log2(10))


class _BadNumber:
    """A number literal the parsers refused, left in the tree so that the walk of
    :func:`check_depth` can name its key: its text (cut short) and what is wrong with it."""

    __slots__ = ("problem", "text")

    def __init__(self, text: str, problem: str) -> None:
        self.text, self.problem = _short_number(text), problem


def _short_number(text: str) -> str:
    digits = sum(c.isdigit() for c in text)
    return text if len(text) <= 24 else f"{text[:10]}...{text[-6:]} ({digits} digits)"


def _too_many_digits(text: str) -> bool:
    return len(text) > MAX_NUMBER_DIGITS and sum(c.isdigit() for c in text) > MAX_NUMBER_DIGITS


_DIGITS_PROBLEM = f"more than {MAX_NUMBER_DIGITS} digits (a config number has at most that many)"
_FINITE_PROBLEM = "not a finite number (allowed: |x| < 1.8e308)"


def _json_int(text: str) -> int | _BadNumber:
    return _BadNumber(text, _DIGITS_PROBLEM) if _too_many_digits(text) else int(text)


def _float_or_bad(text: str, literal_inf: bool) -> float | _BadNumber:
    if _too_many_digits(text):
        return _BadNumber(text, _DIGITS_PROBLEM)
    value = float(text)
    if not math.isfinite(value) and not literal_inf:
        return _BadNumber(text, _FINITE_PROBLEM)  # 1e999: an overflow, never meant as inf
    return value


def _json_float(text: str) -> float | _BadNumber:
    return _float_or_bad(text, literal_inf=False)


def _json_constant(text: str) -> _BadNumber:
    return _BadNumber(text, f"{_FINITE_PROBLEM}; {text} is not JSON")


def _toml_float(text: str) -> float | _BadNumber:
    # TOML spells inf and nan out (``inf``, ``-nan``): those are left to the config's checks,
    # which name the key and its range; an overflowing literal (1e999) is refused here.
    return _float_or_bad(text, literal_inf=text.lstrip("+-") in ("inf", "nan"))


def split_list(text: str) -> list[str]:
    """The items of a comma-separated list (``"a, b,"`` → ``["a", "b"]``): stripped, empty ones
    dropped, as ``--free``, ``--only`` and the API's text arguments take them."""
    return [item.strip() for item in text.split(",") if item.strip()]


def first_repeated(items: Any) -> Any:
    """The first item of ``items`` given a second time (hashable items), or None: the keys a
    study, a fit or a web request takes once each."""
    seen: set[Any] = set()
    for item in items:
        if item in seen:
            return item
        seen.add(item)
    return None


def short_repr(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters (a pasted megabyte is not repeated back); a
    boolean as TOML and JSON spell it, ``true``/``false`` (``n = True`` read as Python, not as
    the file the user wrote: a hostile-input trial)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    text = reprlib_repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def check_depth(
    data: Any, what: str = "config", max_depth: int = MAX_DEPTH, root: str = ""
) -> None:
    """Raise :class:`ConfigError` when ``data`` nests deeper than ``max_depth`` (iterative), has
    a key that is not text (a JSON key may be a lone surrogate, which no file can hold), or holds
    a number of more than :data:`MAX_NUMBER_DIGITS` digits or one a parser refused.

    Parameters
    ----------
    data : any
        A parsed tree of dicts and lists (TOML or JSON).
    what : str
        What the tree is, for the message (``"config"``, a file name).
    max_depth : int
        Levels allowed; a scalar is 0 deep, ``{"a": 1}`` 1 deep.
    root : str
        The dotted key of ``data`` itself in messages about a number (``"--set throw.x"``);
        ``""``: the tree is a whole config (keys are named from its top, ``data`` itself as
        ``what``).
    """
    stack = [(data, 0)]
    bad_number = False
    while stack:  # fast: no key paths (a config may hold 64 rings of 20,000 vertices)
        node, depth = stack.pop()
        kind = type(node)
        if kind is float or kind is str:  # the common leaves, first
            continue
        if not isinstance(node, dict | list | tuple):
            if isinstance(node, _BadNumber | int) and _is_bad_number(node):
                bad_number = True
            continue
        if depth >= max_depth:
            raise _too_deep(what, max_depth)
        if isinstance(node, dict):
            for key in node:
                if not isinstance(key, str) or not _is_text(key):
                    raise ConfigError(f"{what}: the key {short_repr(key)} is not valid text")
            stack.extend((child, depth + 1) for child in node.values())
        else:
            stack.extend((child, depth + 1) for child in node)
    if bad_number:
        _name_bad_number(data, what, root)


def _is_bad_number(value: Any) -> bool:
    return isinstance(value, _BadNumber) or value.bit_length() > _MAX_INT_BITS


def _name_bad_number(data: Any, what: str, root: str) -> None:
    """Raise for the first bad number of ``data`` (a tree already checked), naming its key."""
    stack = [(data, root)]
    while stack:
        node, key = stack.pop()
        if isinstance(node, dict):
            prefix = f"{key}." if key else ""
            stack.extend((child, prefix + _short_key(k)) for k, child in reversed(node.items()))
        elif isinstance(node, list | tuple):
            stack.extend((child, f"{key}[{i}]") for i, child in reversed(list(enumerate(node))))
        elif isinstance(node, _BadNumber | int) and _is_bad_number(node):
            _check_number(node, key or what)


def _check_number(value: Any, key: str) -> None:
    """A :class:`ConfigError` naming ``key`` for a refused literal or an int too long to mean."""
    if isinstance(value, _BadNumber):
        raise ConfigError(f"{key} = {value.text}: {value.problem}")
    if isinstance(value, int) and value.bit_length() > _MAX_INT_BITS:
        # never str(value): past 4,300 digits Python refuses to write it
        digits = math.floor(math.log10(abs(value))) + 1  # log10 takes any int
        raise ConfigError(f"{key} = an integer of {digits} digits: {_DIGITS_PROBLEM}")


def _is_text(text: str) -> bool:
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:  # a lone surrogate
        return False
    return True


def _too_deep(what: str, max_depth: int = MAX_DEPTH) -> ConfigError:
    return ConfigError(f"{what}: nested deeper than {max_depth} levels (a config is 3)")


def loads_toml(text: str, what: str = "config") -> dict[str, Any]:
    """Parse TOML text, depth- and number-bounded; any failure is a :class:`ConfigError` naming
    ``what`` (or, for a bad number, its dotted key)."""
    data = _parse_toml(text.removeprefix("\ufeff"), what)  # a byte-order mark (Notepad's)
    check_depth(data, what)
    return data


_AT_LINE = re.compile(r"\(at line (\d+), column (\d+)\)")
#: Characters of the line quoted on either side of the column a TOML error points at.
_TOML_WINDOW = 30


def _toml_line(text: str, exc: Exception) -> str:
    """The line a TOML error points at, quoted (a long one as the 60 characters around the
    column, marked "…" where cut), and for a value written twice that it is a key given twice:
    tomllib says only "Cannot overwrite a value (at line 92, column 15)" (the new-user trial).
    Lines are counted as tomllib counts them, at ``\n`` only."""
    found = _AT_LINE.search(str(exc))
    lines = text.split("\n")
    if found is None or not 1 <= int(found.group(1)) <= len(lines):
        return ""
    line = lines[int(found.group(1)) - 1].rstrip("\r")
    column = int(found.group(2)) - 1
    lo, hi = max(column - _TOML_WINDOW, 0), column + _TOML_WINDOW
    shown = ("…" if lo else "") + line[lo:hi].strip() + ("…" if hi < len(line) else "")
    return f": {shown!r}{_overwritten(line) if 'overwrite' in str(exc).lower() else ''}"


#: A quoted TOML key (its dots are the key's, not a table path's).
_QUOTED_KEY = re.compile(r"\"(?:[^\"\\]|\\.)*\"|'[^']*'")


def _overwritten(line: str) -> str:
    """What "Cannot overwrite a value" means on ``line``: a key given twice, or, where the line
    is a table's header or names a dotted key, also a key that holds a value used as a table
    (``[x]`` or ``x.b = 2`` after ``x = 1``: tomllib says the same for both)."""
    bare = _QUOTED_KEY.sub('""', line.strip())  # a quoted key's dots and "=" are its own
    if bare.startswith("[") or "." in bare.split("=", 1)[0]:  # a table, or a dotted key
        return ", a key given twice, or a key that holds a value used as a table"
    return ", a key given twice"


#: An integer literal of TOML too long for Python to read (``int`` refuses past 4,300 digits).
_LONG_INT = re.compile(r"(?<![\w.\"'])[+-]?\d[\d_]{" + str(MAX_NUMBER_DIGITS) + r",}(?![\w.])")


def _parse_toml(text: str, what: str) -> Any:
    try:
        return tomllib.loads(text, parse_float=_toml_float)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{what}: not valid TOML ({exc}{_toml_line(text, exc)})") from None
    except RecursionError:
        raise _too_deep(what) from None
    except ValueError:  # an int past Python's digit limit: tomllib cannot hook its ints
        pass
    # Read it again with each long integer as a marker string, so that the walk names its key.
    markers: dict[str, _BadNumber] = {}

    def mark(match: re.Match[str]) -> str:
        marker = f"\ue000{len(markers)}"
        markers[marker] = _BadNumber(match.group().replace("_", ""), _DIGITS_PROBLEM)
        return f'"{marker}"'

    try:
        data = tomllib.loads(_LONG_INT.sub(mark, text), parse_float=_toml_float)
    except (ValueError, RecursionError):
        data = None
    found = _find_markers(data, markers)
    if found is not None:
        return found
    raise ConfigError(f"{what}: a number of {_DIGITS_PROBLEM}")


def _find_markers(data: Any, markers: dict[str, _BadNumber]) -> Any:
    """``data`` with its marker strings back as the refused numbers, or None if it has none."""
    if data is None:
        return None
    hit = False

    def back(node: Any) -> Any:
        nonlocal hit
        if isinstance(node, str) and node in markers:
            hit = True
            return markers[node]
        return node

    stack = [data]
    while stack:  # iterative: the tree was read, so it is at most tomllib's depth
        node = stack.pop()
        if isinstance(node, dict):
            for key, child in node.items():
                node[key] = back(child)
                stack.append(child)
        elif isinstance(node, list):
            node[:] = [back(child) for child in node]
            stack.extend(node)
    return data if hit else None


class _DuplicateKey(Exception):
    """A JSON object names a key twice (``args``: the key, and the object's keys)."""


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """``json.loads``'s object hook: the object, or :class:`_DuplicateKey` for a repeated key."""
    out = dict(pairs)
    if len(out) != len(pairs):
        seen: set[str] = set()
        for key, _ in pairs:
            if key in seen:
                raise _DuplicateKey(key, list(out))
            seen.add(key)
    return out


class _Pairs(list):
    """A JSON object as the pairs it was written with (a repeated key kept: :func:`_twice_at`)."""


def _twice_at(text: str | bytes, key: str) -> str | None:
    """Where the first object (in the order json completes them: children first) that gives
    ``key`` twice sits in ``text``: its dotted path (``throw``, ``boomerang.arms[0]``), "" for
    the top-level object, or None if that cannot be told."""
    try:
        data = json.loads(text, parse_int=_json_int, parse_float=_json_float,
                          parse_constant=_json_constant, object_pairs_hook=_Pairs)  # fmt: skip
    except (ValueError, RecursionError):
        return None
    found: list[str] = []

    def walk(value: Any, path: tuple) -> None:
        children = (
            value if isinstance(value, _Pairs)
            else enumerate(value) if isinstance(value, list) else ()
        )  # fmt: skip
        for name, child in children:
            if not found:
                walk(child, (*path, name))
        if not found and isinstance(value, _Pairs) and [k for k, _ in value].count(key) > 1:
            # (a key "" has no dotted form: the path's parts as written)
            found.append("" if not path else _dotted(path) if all(path) else repr(list(path)))

    walk(data, ())
    return found[0] if found else None


def loads_json(text: str | bytes, what: str = "config") -> Any:
    """Parse JSON text, depth- and number-bounded; any failure is a :class:`ConfigError` naming
    ``what`` (or, for a bad number, its dotted key).

    A number is read by bounded parsers: more than :data:`MAX_NUMBER_DIGITS` digits, a float
    that overflows (``1e999``) and the non-JSON ``NaN``/``Infinity`` are refused, naming the
    key they sit at (``air.wind_mps[1] = ...``). A key twice in one object is refused (the
    last would silently win), and a leading UTF-8 byte-order mark is ignored.
    """
    if isinstance(text, bytes) and text.startswith(codecs.BOM_UTF8):
        text = text[len(codecs.BOM_UTF8) :]  # RFC 8259 §8.1: a parser may ignore it
    elif isinstance(text, str) and text.startswith("\ufeff"):
        text = text[1:]
    try:
        data = json.loads(
            text,
            parse_int=_json_int,
            parse_float=_json_float,
            parse_constant=_json_constant,
            object_pairs_hook=_unique_keys,
        )
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ConfigError(f"{what}: not valid JSON ({exc})") from None
    except _DuplicateKey as exc:
        key, keys = exc.args
        at = _twice_at(text, key)
        where = (
            f"in one object (of {short_repr(keys)})" if at is None
            else f"in {short_repr(at)}" if at else "in the top-level object"
        )  # fmt: skip
        raise ConfigError(
            f"{what}: the key {short_repr(key)} appears twice {where}; JSON readers differ on "
            "which one counts, so neither is taken"
        ) from None
    except RecursionError:
        raise _too_deep(what) from None
    check_depth(data, what)
    return data


#: A decimal number as typed, which float() reads and TOML may not (".5", "5.", "05", "+1.").
_PLAIN_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


def parse_value(text: str, what: str | None = None) -> Any:
    """A ``--set`` value: a TOML literal if it parses (``false``, ``2.5``, ``[1, 0]``), or text.

    Parameters
    ----------
    text : str
        The value as typed.
    what : str, optional
        What it is for the message, e.g. ``"--set throw.speed_mps"``.

    Raises
    ------
    ConfigError
        When the literal nests deeper than :data:`MAX_DEPTH`, or holds a number of more than
        :data:`MAX_NUMBER_DIGITS` digits (the message starts with ``what``).
    """
    what = what or f"value {short_repr(text)}"
    try:
        value = _parse_toml(f"v = {text}", what)["v"]
    except ConfigError as exc:
        if str(exc).startswith(f"{what}: not valid TOML"):
            # a number as people write it and TOML does not (".5", "5.", "05"): the number
            return float(text) if _PLAIN_NUMBER.fullmatch(text.strip()) else text
        raise
    check_depth(value, what, root=what)
    return value


def _node_of(annotation: Any) -> Any:
    """The config node class inside an annotation (``tuple[Arm, ...] | None`` gives ``Arm``)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        node = _node_of(arg)
        if isinstance(node, type) and issubclass(node, BaseModel):
            return node
    return annotation


def _field_range(root: type[BaseModel], loc: tuple) -> str | None:
    """The allowed range of the field at ``loc``, from its pydantic constraints."""
    model: Any = root
    info = None
    for part in loc:
        if not (isinstance(model, type) and issubclass(model, BaseModel)):
            return None
        info = model.model_fields.get(str(part))
        if info is None:
            return None
        model = _node_of(info.annotation)
    if info is None:
        return None
    lo = hi = None
    lo_open = hi_open = False
    for meta in info.metadata:
        for attr, is_lo, is_open in (("gt", 1, 1), ("ge", 1, 0), ("lt", 0, 1), ("le", 0, 0)):
            value = getattr(meta, attr, None)
            if value is None:
                continue
            if is_lo:
                lo, lo_open = value, bool(is_open)
            else:
                hi, hi_open = value, bool(is_open)
    if lo is None and hi is None:
        return None
    left = ("(" if lo_open else "[") + ("-inf" if lo is None else f"{lo:g}")
    right = ("inf" if hi is None else f"{hi:g}") + (")" if hi_open else "]")
    return f"{left}, {right}"


def kind_of(value: Any) -> str:
    """What ``value`` is, in the words of a config file (never a Python type name)."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return "true/false"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return "text"
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list | tuple):
        return "an array"
    return "a value of another kind"


#: pydantic's words for Python types, in a config file's words (STYLE.md 11: the user reads
#: their file's terms, never ``tuple`` or a class name such as ``Arm``).
_PLAIN_WORDS = (
    (re.compile(r" or instance of [A-Za-z_]\w*"), ""),
    (re.compile(r"\ba valid dictionary\b"), "a table"),
    (re.compile(r"\ba valid (?:tuple|list)\b"), "an array"),
    (re.compile(r"\ba valid string\b"), "text"),
    (re.compile(r"\ba valid integer\b"), "a whole number"),
    (re.compile(r"\ba valid boolean\b"), "true or false"),
)


def _plain(message: str) -> str:
    for pattern, words in _PLAIN_WORDS:
        message = pattern.sub(words, message)
    return message


_BOUND_WORDS = {
    "greater_than": ("gt", "greater than"),
    "greater_than_equal": ("ge", "greater than or equal to"),
    "less_than": ("lt", "less than"),
    "less_than_equal": ("le", "less than or equal to"),
}


def _bound_message(error: Any) -> str | None:
    """pydantic's bound message with the bound as ``%g`` (it writes 1e-30 out in 31 digits)."""
    kind = _BOUND_WORDS.get(error["type"])
    if kind is None:
        return None
    bound = (error.get("ctx") or {}).get(kind[0])
    if not isinstance(bound, float):
        return None
    return f"Input should be {kind[1]} {bound:g}"


#: Most problems :func:`format_errors` names; the rest are counted ("… and 21,490 more"). A
#: 64 kB request of 21,500 empty outline rings had made 21,500 parts and, compared pairwise,
#: taken two minutes to describe.
MAX_ERROR_PARTS = 10


def format_errors(exc: ValidationError, root: type[BaseModel], once: bool = False) -> str:
    """One line for a pydantic error of the tree ``root``: each part names its dotted key, the
    value (cut short) and the allowed range; parts are joined with ``"; "``, at most
    :data:`MAX_ERROR_PARTS` of them. ``once``: errors that differ only in their entry's index
    said once, "(the same for boomerang.arms[1] and boomerang.arms[2])" (:func:`_grouped`)."""
    errors: list[Any] = list(exc.errors())
    # every proper prefix of an error's location: a "too short" list whose items have their own
    # errors is left out (one pass, not a comparison of every pair of errors); "at least 1 item
    # ... not 0" only echoes the bad items named on their own
    inner = {e["loc"][:i] for e in errors for i in range(1, len(e["loc"]))}
    errors = [e for e in errors if not (e["type"] == "too_short" and e["loc"] in inner)]
    errors, same = _grouped(errors) if once else (errors, {})
    said_allowed: dict[str, str] = {}  # each list of allowed keys said once, then "as in" it
    lines = []
    for i, error in enumerate(errors[:MAX_ERROR_PARTS]):
        text = _part(error, root, said_allowed)
        lines.append(f"{text} (the same for {_and(same[i])})" if i in same else text)
    if len(errors) > MAX_ERROR_PARTS:  # counted, not described
        lines.append(f"… and {len(errors) - MAX_ERROR_PARTS:,} more problems")
    return "; ".join(lines)


def _grouped(errors: list[dict]) -> tuple[list[dict], dict[int, list[str]]]:
    """``errors`` with those that differ only in their first entry index (the same fault in
    every arm: the new-user trial's ``--set 'boomerang.arms[*].coning_deg=99'``) kept once;
    and, by the kept one's place, the entries (``boomerang.arms[1]``) of the others."""
    kept: list[dict] = []
    same: dict[int, list[str]] = {}
    where: dict[tuple, int] = {}
    for error in errors:
        loc = error["loc"]
        at = next((j for j, p in enumerate(loc) if isinstance(p, int)), None)
        if at is None:
            kept.append(error)
            continue
        # a missing key's input is its table, which differs from entry to entry
        given = None if error["type"] == "missing" else repr(error.get("input"))
        group = (error["type"], error["msg"], given, loc[:at], loc[at + 1 :])
        if group in where:
            same[where[group]].append(_dotted(loc[: at + 1]))
            continue
        where[group] = len(kept)
        same[len(kept)] = []
        kept.append(error)
    return kept, {i: entries for i, entries in same.items() if entries}


def _and(items: list[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} and {items[-1]}"


def _part(error: dict, root: type[BaseModel], said_allowed: dict[str, str]) -> str:
    """One error's part of :func:`format_errors`' line (``said_allowed``: each list of allowed
    keys said so far, by the table it was said for)."""
    loc = tuple(p for p in error["loc"] if not isinstance(p, int))
    key = _dotted(error["loc"])
    if error["type"] == "extra_forbidden":
        allowed = ", ".join(_allowed_keys(root, loc[:-1])) or "none"
        table = _short_key(_dotted(error["loc"][:-1]))  # (a key may hold a dot itself)
        if allowed in said_allowed:  # (each part stands alone in the web API's details)
            allowed = f"as in {said_allowed[allowed]}"
        else:
            said_allowed[allowed] = table
        name = str(error["loc"][-1])
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
            # a key no table could have ("a b", "x]", ""): named after its table, quoted, so
            # that the dotted key is not misread (the web's loc had been "throw.a" for "a b")
            return f"{table or 'config'}: unknown key {short_repr(name)} (allowed: {allowed})"
        return f"{_short_key(key)}: unknown key (allowed: {allowed})"
    if error["type"] == "missing":  # its input is the table it is missing from: not repeated
        allowed_range = _field_range(root, loc)
        where = f" (allowed range {allowed_range})" if allowed_range else ""
        return f"{key}: missing, a required key{where}"
    message = _plain(_bound_message(error) or error["msg"].removeprefix("Value error, "))
    got = short_repr(error.get("input"))
    if not loc:
        # a check of the whole tree that names its own key (boomerang.arms[0].section = …)
        names_key = re.match(r"[a-z_0-9]+(\.[a-z_0-9]+|\[\d+\])+ = ", message)
        return message if names_key else f"config: {message}"
    self_contained = message.startswith(key + ".")
    if re.match(r"[a-z_0-9]+ = ", message) and isinstance(error.get("input"), dict):
        text = f"{key}.{message}"  # a node's own check names its key: boomerang.arms[0].x = …
    else:
        text = message if self_contained else f"{key} = {got}: {message}"
    allowed_range = _field_range(root, loc)
    if allowed_range and "allowed range" not in text:
        text += f" (allowed range {allowed_range})"
    return text


def _dotted(loc: tuple) -> str:
    """An error location as a dotted key (``boomerang.arms[0].length_m``; the root ``config``)."""
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in loc).lstrip(".") or "config"


def _short_key(key: str) -> str:
    """A dotted key as typed, or its ``repr`` when it is long or has unprintable characters."""
    return key if key.isprintable() and len(key) <= 60 else short_repr(key)


def _allowed_keys(root: type[BaseModel], parent: tuple) -> list[str]:
    model: Any = root
    for part in parent:
        info = getattr(model, "model_fields", {}).get(str(part))
        if info is None:
            return []
        model = _node_of(info.annotation)
    return list(getattr(model, "model_fields", {}))
