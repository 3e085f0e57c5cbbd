"""The browser app of ``boomsim serve``: one page and a JSON API (needs the ``web`` extra).

``create_app(limits=Limits(...))`` returns the FastAPI app; ``docs/web.md`` describes the page,
the API and the limits.
"""

from boomsim.web._limits import Limits
from boomsim.web.app import create_app

__all__ = ["Limits", "create_app"]
