"""boomsim — a tested simulator of boomerang flight.

The public API is what this module exports; everything else is private and may change.
"""

from boomsim._version import __version__
from boomsim.aero.averaged import (
    AveragedCoefficients,
    AveragedLoads,
    averaged_coefficients,
    averaged_loads,
)
from boomsim.config import (
    Config,
    ConfigError,
    default_config,
    dump_toml,
    load_config,
    override,
)
from boomsim.flight import SUMMARY_KEYS, Flight, load_flight
from boomsim.simulate import simulate

__all__ = [
    "SUMMARY_KEYS",
    "AveragedCoefficients",
    "AveragedLoads",
    "Config",
    "ConfigError",
    "Flight",
    "__version__",
    "averaged_coefficients",
    "averaged_loads",
    "default_config",
    "dump_toml",
    "load_config",
    "load_flight",
    "override",
    "simulate",
]
