"""The outline import of ``POST /api/outline``, as it runs in a worker process (``_worker``).

Importing this module imports everything the job needs (shapely, svgelements, ezdxf, the
outline reader and the planform report), so that the fork server holds them loaded and each
job starts at once. The job answers plain data — ``("ok", body)`` or ``("refused", details)``
— so that nothing but dicts, lists and strings crosses the process boundary.
"""

from __future__ import annotations

import json
from typing import Any

import ezdxf  # noqa: F401 - loaded here once, in the fork server
import shapely  # noqa: F401
import svgelements  # noqa: F401

from boomsim.config import ConfigError, config_from_dict
from boomsim.models.bet.from_outline import outline_boomerang
from boomsim.models.bet.outline_io import OutlineError, parse_outline
from boomsim.models.bet.report import planform_report

__all__ = ["import_outline"]


def _refused(message: str, loc: str = "body") -> tuple[str, list[dict[str, str]]]:
    """A 422's details: ``loc`` the query parameter at fault, or ``"body"`` (the file)."""
    return "refused", [{"loc": loc, "msg": message}]


def import_outline(data: bytes, options: dict[str, Any], max_table_bytes: int) -> tuple[str, Any]:
    """Parse an outline (from memory) and build its config tables and report.

    Parameters
    ----------
    data : bytes
        The uploaded file.
    options : dict
        ``kind``, ``units``, ``scale`` and the keywords of
        :func:`~boomsim.models.bet.from_outline.outline_boomerang`.
    max_table_bytes : int
        Largest JSON of the config tables answered (it must fit one flight request).

    Returns
    -------
    tuple
        ``("ok", {"config": tables, "planform": report})`` or ``("refused", details)``, the
        details a list of ``{"loc", "msg"}`` for a 422.
    """
    opts = dict(options)
    try:
        polygon = parse_outline(
            data, opts.pop("kind"), units=opts.pop("units"), scale=opts.pop("scale", 1.0)
        )
        imported = outline_boomerang(polygon, **opts)
    except OutlineError as exc:  # options named as the query parameters
        return _refused(exc.render("api"), exc.param or "body")
    tables = imported.config
    size = len(json.dumps(tables))
    if size > max_table_bytes:
        return _refused(
            f"the imported outline is {size:,} bytes as JSON, more than this server takes in one "
            f"flight request ({max_table_bytes:,}); draw it with fewer points"
        )
    try:
        report = planform_report(config_from_dict(tables))
    except ConfigError as exc:  # pragma: no cover - outline_boomerang writes valid tables
        return _refused(str(exc))
    return "ok", {"config": tables, "planform": report}
