"""TOML text a person can edit: a config's tables with their arrays on few lines.

``tomli_w`` writes every element of an array on a line of its own, so an outline of 300 points
became 600 lines of a ``found.toml``. :func:`toml_text` writes the same document with each
array inline, wrapped at 100 columns; scalars are written by ``tomli_w`` (its quoting and its
exact floats). ``tomllib.loads(toml_text(data))`` is ``data`` again, types included, for any
tree of tables, arrays of tables, arrays and scalars (tested).
"""

from __future__ import annotations

import json
import re
from typing import Any

__all__ = ["inline", "toml_text", "wrap"]

#: Width the arrays are wrapped to [characters].
WIDTH = 100
_BARE = re.compile(r"[A-Za-z0-9_-]+")


def inline(value: Any) -> str:
    """A nested list of numbers as one TOML inline array (floats exact, as ``repr`` gives)."""
    if isinstance(value, list | tuple):
        return "[" + ", ".join(inline(v) for v in value) + "]"
    return repr(value) if isinstance(value, int) else repr(float(value))


def wrap(items: list[str], first: str, indent: str, width: int = WIDTH) -> list[str]:
    """``first`` and the comma-separated ``items`` wrapped to ``width``, closed by ``]``."""
    if not items:
        return [first + "]"]
    lines, line = [], first
    for i, item in enumerate(items):
        piece = item + ("," if i < len(items) - 1 else "]")
        if len(line) + len(piece) + 1 > width and line.strip() not in ("", first.strip()):
            lines.append(line)
            line = indent + piece
        else:
            line += ("" if line.endswith("[") else " ") + piece
    lines.append(line)
    return lines


def _key(key: str) -> str:
    """A key as TOML writes it: bare when it may be, else a quoted basic string."""
    return key if _BARE.fullmatch(key) else json.dumps(key, ensure_ascii=False)


def _value(key: str, value: Any) -> list[str]:
    """``key = value`` as lines: an array of numbers inline and wrapped, else ``tomli_w``'s."""
    import tomli_w

    name = _key(key)
    if isinstance(value, list | tuple) and value and _numbers(value):
        if all(isinstance(v, list | tuple) for v in value):  # rows: one (wrapped) row a line
            lines = [f"{name} = ["]
            for row in value:
                row_lines = wrap([inline(v) for v in row], "    [", "     ", WIDTH - 1)
                row_lines[-1] += ","
                lines += row_lines
            return [*lines, "]"]
        return wrap([inline(v) for v in value], f"{name} = [", "    ")
    return tomli_w.dumps({key: value}).rstrip("\n").split("\n")


def _numbers(value: Any) -> bool:
    if isinstance(value, list | tuple):
        return all(_numbers(v) for v in value)
    return isinstance(value, int | float) and not isinstance(value, bool)


def _tables(value: Any) -> bool:
    """A table, or an array of tables (written under headers, not as a value)."""
    if isinstance(value, dict):
        return True
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def _body(path: tuple[str, ...], table: dict[str, Any]) -> list[str]:
    """The keys of a table, then its sub-tables and arrays of tables under their headers."""
    lines = [line for k, v in table.items() if not _tables(v) for line in _value(k, v)]
    for key, value in table.items():
        if not _tables(value):
            continue
        head = ".".join(_key(part) for part in (*path, key))
        for entry in [value] if isinstance(value, dict) else value:
            header = f"[{head}]" if isinstance(value, dict) else f"[[{head}]]"
            lines += ["", header, *_body((*path, key), entry)]
    return lines


def toml_text(data: dict[str, Any]) -> str:
    """A document (a config's ``to_dict()``) as TOML, its arrays inline (module docstring)."""
    lines = _body((), data)
    return "\n".join(lines).lstrip("\n") + "\n"
