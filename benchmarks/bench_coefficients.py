"""Averaged coefficients: compiled closed forms vs scipy quadrature of the same integrals."""

import numpy as np

from boomsim import averaged_coefficients
from boomsim.aero.averaged import quadrature
from run import best_of


def run():
    chi = np.linspace(0.0, 3.0, 10)
    averaged_coefficients(chi)  # compile
    ours = best_of(lambda: averaged_coefficients(chi), repeat=20, number=10)
    base = best_of(lambda: [quadrature(c) for c in chi], repeat=2)
    return [("averaged coefficients, 10 points (closed forms vs quad)", ours, base)]
