"""Hypothesis strategies for hostile config trees (issue 12, item 11), shared by the fuzzers.

A tree mixes the real tables and keys with unknown ones, right and wrong types, extreme floats
(inf, nan, 1e308, subnormals, -0.0), huge integers, booleans, odd unicode and deep nesting.
"""

from __future__ import annotations

from typing import Any

from hypothesis import strategies as st

from boomsim.config import Config

TABLES = list(Config.model_fields)
KEYS = {t: list(Config.model_fields[t].annotation.model_fields) for t in TABLES}

#: Polar sources the fuzzers may name: never one that computes (neuralfoil, xfoil) — a fuzzer
#: checks input handling, not the airfoil solvers.
SAFE_TEXT = ["thin", "left", "right", "paper", "bet", "standard", "paper-v120", "[/x]", ":smile:"]


#: Characters that break naive code: control and format characters, a right-to-left override,
#: zero-width and BOM, combining marks, astral and emoji, casing traps, TOML/markup syntax.
ODD_CHARS = list("\x00\x07\t\n\r\x1b\u202e\u200b\ufeff\u0301éßİı𝔘😄中[]/:=.,\"'\\#{}aZ1 -_")


def odd_text(surrogates: bool) -> st.SearchStrategy[str]:
    """Short text of :data:`ODD_CHARS` (and lone surrogates when the format can carry them:
    JSON can, TOML cannot), or a known word. An explicit alphabet keeps hypothesis from building
    its unicode tables (10 s on first use)."""
    alphabet = ODD_CHARS + (["\ud800", "\udfff"] if surrogates else [])
    return st.one_of(st.sampled_from(SAFE_TEXT), st.text(st.sampled_from(alphabet), max_size=12))


EXTREME_FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 5e-324, 1e-300, 1e300, 1.7976931348623157e308, 20.0, 0.5]),
)
BIG_INTS = st.one_of(st.integers(-(10**30), 10**30), st.sampled_from([0, 1, 2, 10, 10**400]))


def scalars(surrogates: bool, nan: bool = True) -> st.SearchStrategy[Any]:
    floats = EXTREME_FLOATS if nan else st.floats(allow_nan=False, allow_infinity=False)
    return st.one_of(st.booleans(), floats, BIG_INTS, odd_text(surrogates))


def values(surrogates: bool, nan: bool = True) -> st.SearchStrategy[Any]:
    """A scalar, or a short list or table of them (one level: deep trees come from
    :func:`nested`; a recursive strategy cost 4x the time to draw)."""
    leaf = scalars(surrogates, nan)
    return st.one_of(
        leaf,
        leaf,
        st.lists(leaf, max_size=4),
        st.dictionaries(odd_text(surrogates), leaf, max_size=2),
    )


def nested(depth: int, leaf: Any = 1, kind: str = "list") -> Any:
    """``depth`` levels of lists (or dicts keyed "a") around ``leaf``, built without recursion."""
    node = leaf
    for _ in range(depth):
        node = [node] if kind == "list" else {"a": node}
    return node


def table(name: str, surrogates: bool, nan: bool) -> st.SearchStrategy[dict[str, Any]]:
    """A table with some of its real keys and perhaps unknown ones, any values."""
    known = st.dictionaries(st.sampled_from(KEYS[name]), values(surrogates, nan), max_size=3)
    unknown = st.dictionaries(odd_text(surrogates), values(surrogates, nan), max_size=1)
    return st.builds(lambda a, b: {**b, **a}, known, unknown)


def config_trees(
    surrogates: bool = True, nan: bool = True, deep: bool = True
) -> st.SearchStrategy[Any]:
    """Config-shaped trees: mostly real tables, sometimes wrong at the top, sometimes deep."""
    tables = st.fixed_dictionaries(
        {}, optional={name: table(name, surrogates, nan) for name in TABLES}
    )
    wrong_top = st.dictionaries(odd_text(surrogates), values(surrogates, nan), max_size=3)
    deep_tree = st.builds(
        lambda depth, kind, where: {where: {"x": nested(depth, 1, kind)}},
        st.integers(10, 1500),
        st.sampled_from(["list", "dict"]),
        st.sampled_from(TABLES),
    )
    if not deep:
        return st.one_of(tables, tables, tables, wrong_top)
    return st.one_of(tables, tables, tables, wrong_top, deep_tree)


#: A stand-in for a number no encoder writes (json and tomli_w refuse an int past 4,300 digits):
#: a fuzzer puts it in a tree and replaces it, quoted, in the text by one of :data:`HUGE_LITERALS`
#: (issue 19, part 2, item 3).
HUGE_MARK = "@@huge-number@@"
HUGE_LITERALS = st.sampled_from(
    [
        "1" * 5000,
        "-" + "9" * 4400,
        "1" * 150,
        "0." + "1" * 5000,
        "1" + "0" * 400 + ".5",
        "1e999",
        "-1e999",
        "1" * 5000 + "e-4990",
    ]
)


def huge_number_trees() -> st.SearchStrategy[dict[str, Any]]:
    """A real table whose real key holds :data:`HUGE_MARK`, alone or in a list."""
    return st.builds(
        lambda table_key, in_list: {
            table_key[0]: {table_key[1]: [0, HUGE_MARK] if in_list else HUGE_MARK}
        },
        st.sampled_from([(t, k) for t in TABLES for k in KEYS[t]]),
        st.booleans(),
    )


def with_huge_number(text: str, literal: str) -> str:
    """``text`` with the quoted :data:`HUGE_MARK` replaced by ``literal``."""
    return text.replace(f'"{HUGE_MARK}"', literal)


def names_a_field(message: str, origin: str = "") -> bool:
    """True when the error starts with what it is about: a config key or table
    (``throw.speed_mps = ...``), an unknown key (``foo: unknown key``), ``config``, or
    ``origin`` (the file, option or request part the text came from)."""
    if origin and message.startswith(origin):
        return True
    first = message.split("; ", 1)[0]
    head = first.split(": ", 1)[0].split(" = ", 1)[0]
    quoted = head[:1] in ("'", '"')  # an odd key is shown as its repr
    # a refused number names the key it sits at, known or not (issue 19, part 2, item 3)
    number = " = " in first and ("digits" in first or "not a finite number" in first)
    known = head.split(".")[0] in TABLES
    return head == "config" or known or quoted or number or ": unknown key (" in first
