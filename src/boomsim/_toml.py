"""TOML text a person can edit: a config's tables with their arrays on few lines.

``tomli_w`` writes every element of an array on a line of its own, so an outline of 300 points
became 600 lines of a ``found.toml``. :func:`toml_text` writes the same document with each
array inline, wrapped at 100 columns; scalars are written by ``tomli_w`` (its quoting and its
exact floats). ``tomllib.loads(toml_text(data)) == data`` for every config tree (tested).
"""

from __future__ import annotations

from typing import Any

__all__ = ["inline", "toml_text", "wrap"]

#: Width the arrays are wrapped to [characters].
WIDTH = 100


def inline(value: Any) -> str:
    """A nested list of numbers as one TOML inline array (floats exact, as ``repr`` gives)."""
    if isinstance(value, list | tuple):
        return "[" + ", ".join(inline(v) for v in value) + "]"
    return repr(value) if isinstance(value, int) else repr(float(value))


def wrap(items: list[str], first: str, indent: str, width: int = WIDTH) -> list[str]:
    """``first`` and the comma-separated ``items`` wrapped to ``width``, closed by ``]``."""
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


def _value(key: str, value: Any) -> list[str]:
    """``key = value`` as lines: an array of numbers inline and wrapped, else ``tomli_w``'s."""
    import tomli_w

    if isinstance(value, list | tuple) and value and _numbers(value):
        if all(isinstance(v, list | tuple) for v in value):  # rows: one (wrapped) row a line
            lines = [f"{key} = ["]
            for row in value:
                row_lines = wrap([inline(v) for v in row], "    [", "     ")
                row_lines[-1] += ","
                lines += row_lines
            return [*lines, "]"]
        return wrap([inline(v) for v in value], f"{key} = [", "    ")
    return tomli_w.dumps({key: value}).rstrip("\n").split("\n")


def _numbers(value: Any) -> bool:
    if isinstance(value, list | tuple):
        return all(_numbers(v) for v in value)
    return isinstance(value, int | float) and not isinstance(value, bool)


def _table(head: str, table: dict[str, Any]) -> list[str]:
    """``[head]`` with its keys, then its arrays of tables (``[[head.arms]]``) and sub-tables."""
    lines = [f"[{head}]"]
    nested: list[tuple[str, Any]] = []
    for key, value in table.items():
        if isinstance(value, dict) or (
            isinstance(value, list) and value and all(isinstance(v, dict) for v in value)
        ):
            nested.append((key, value))
        else:
            lines += _value(key, value)
    for key, value in nested:
        if isinstance(value, dict):
            lines += ["", *_table(f"{head}.{key}", value)]
            continue
        for entry in value:
            lines += ["", f"[[{head}.{key}]]"]
            lines += [line for k, v in entry.items() for line in _value(k, v)]
    return lines


def toml_text(data: dict[str, Any]) -> str:
    """A document of tables (a config's ``to_dict()``) as TOML, arrays inline (module docstring)."""
    blocks = ["\n".join(_table(name, table)) for name, table in data.items()]
    return "\n\n".join(blocks) + "\n"
