"""Aerodynamic loads: the paper's averaged closed forms (:mod:`boomsim.aero.averaged`)."""
