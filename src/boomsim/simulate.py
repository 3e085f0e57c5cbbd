"""``simulate(config) -> Flight``: one entry point for both flight models."""

from __future__ import annotations

from boomsim._cancel import check as check_cancelled
from boomsim.config import Config, ConfigError
from boomsim.flight import Flight

__all__ = ["simulate"]


def simulate(config: Config) -> Flight:
    """Fly one boomerang throw.

    Parameters
    ----------
    config : Config
        A validated config (``boomsim.default_config()``, ``load_config``, ``override``). The
        model is ``config.model.name``: ``"paper"`` (level flight, Eqs 21–27) or ``"bet"``
        (6-DOF blade-element).

    Returns
    -------
    Flight
        Immutable result with series, summary, events, status and message.
    """
    if not isinstance(config, Config):
        raise TypeError(f"simulate expects a boomsim Config, got {type(config).__name__}")
    check_cancelled()  # a job past its deadline flies no more (boomsim._cancel)
    if config.model.name == "paper":
        from boomsim.models.paper.model import simulate_paper

        return simulate_paper(config)
    if config.model.name == "bet":
        try:
            from boomsim.models.bet.model import simulate_bet
        except ImportError:
            raise ConfigError(
                "model.name = 'bet': the blade-element model is not available"
            ) from None
        return simulate_bet(config)
    raise ConfigError(f"model.name = {config.model.name!r}: allowed 'paper' or 'bet'")
