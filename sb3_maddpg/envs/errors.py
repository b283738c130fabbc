"""Errors raised for bad scenarios and for simulations that fail.

Both derive from built-in exception types so that generic handlers keep working; the CLI prints
their message as one line and exits non-zero.
"""


class ScenarioError(ValueError):
    """A network, demand or environment setting that cannot work, found before or at start-up."""


class SimulationError(RuntimeError):
    """SUMO failed or died while a simulation was starting or running."""
