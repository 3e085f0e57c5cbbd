"""The base of every config node (:mod:`boomsim.config`): frozen, no unknown keys, strict booleans.

Its own module so that :mod:`boomsim._config_boomerang` and :mod:`boomsim.config` share it.
"""

from __future__ import annotations

import math
import types
from typing import Annotated, Any, Literal, Union, get_args, get_origin

from pydantic import BaseModel, ConfigDict, ValidationInfo, field_validator

__all__ = ["_Node"]


class _Node(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)

    @field_validator("*", mode="before")
    @classmethod
    def _strict_booleans(cls, value: Any, info: ValidationInfo) -> Any:
        """``true``/``false`` only for switches, and never for a number (no ``True`` as 1.0)."""
        field = cls.model_fields[str(info.field_name)]
        is_switch = field.annotation is bool
        if is_switch and not isinstance(value, bool):
            raise ValueError("expected true or false")
        items = value if isinstance(value, list | tuple) else (value,)
        if not is_switch and any(isinstance(v, bool) for v in items):
            raise ValueError(f"expected {_wanted(field.annotation)}, not true/false")
        if _numeric(field.annotation) and _holds_text(value):
            # pydantic's lax mode reads "20" as 20: a number typed as text (speed_mps = "20"
            # in a TOML file) is a mistake to name, not to guess at
            raise ValueError(_text_for_number(value))
        return value


_NUMBERS = (int, float)


def _text_for_number(value: Any) -> str:
    """What is wrong with text given for a number: text, a number past the double's range
    (``1e999``, which the page sends as typed), or a decimal comma (``12,5``)."""
    texts = [
        v for v in (value if isinstance(value, list | tuple) else (value,)) if isinstance(v, str)
    ]
    for text in texts:
        try:
            number = float(text)
        except ValueError:
            number = None
        if number is not None and not math.isfinite(number):
            return f"expected a finite number, got {text.strip()} (beyond a double's range)"
        if number is None and "," in text:
            try:
                float(text.replace(",", "."))
            except ValueError:
                continue
            point = text.strip().replace(",", ".")
            return f"expected a number with a decimal point ({point}), got {text.strip()}"
    return "expected a number such as 20 or 0.5, got text"


def _numeric(annotation: Any) -> bool:
    """Whether a field takes numbers only (``float``, ``int``, a tuple of them, optionally
    ``None``): no text, no choice, no node."""
    leaves: list[Any] = []
    stack = [annotation]
    while stack:
        node = stack.pop()
        args = get_args(node)
        if get_origin(node) is Literal:
            return False
        if get_origin(node) is Annotated:
            stack.append(args[0])
        elif args:
            stack.extend(a for a in args if a is not Ellipsis)
        else:
            leaves.append(node)
    kinds = [leaf for leaf in leaves if leaf is not type(None)]
    return bool(kinds) and all(leaf in _NUMBERS for leaf in kinds)


def _holds_text(value: Any) -> bool:
    """Whether ``value``, or anything in its nested lists and tuples, is text."""
    stack = [value]
    while stack:
        node = stack.pop()
        if isinstance(node, str):
            return True
        if isinstance(node, list | tuple):
            stack.extend(node)
    return False


def _wanted(annotation: Any) -> str:
    """What a field that is not a switch takes, in words: its allowed texts (a ``Literal``, also
    inside ``| None``), ``text`` or ``a number``."""
    choices = _choices(annotation)
    if choices:
        return "one of " + ", ".join(repr(c) for c in choices)
    return "text" if "str" in str(annotation) else "a number"


def _choices(annotation: Any) -> list[Any]:
    if get_origin(annotation) is Literal:
        return list(get_args(annotation))
    if get_origin(annotation) in (Union, types.UnionType):
        return [c for arg in get_args(annotation) for c in _choices(arg)]
    return []
