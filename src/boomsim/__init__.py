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

__all__ = [
    "AveragedCoefficients",
    "AveragedLoads",
    "__version__",
    "averaged_coefficients",
    "averaged_loads",
]
