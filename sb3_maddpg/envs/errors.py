"""Errors raised for bad scenarios and for simulations that fail, and the warning for degenerate episodes.

They derive from built-in types so that generic handlers and warning filters keep working; the CLI
prints an error's message as one line and exits non-zero.
"""


class ScenarioError(ValueError):
    """A network, demand or environment setting that cannot work, found before or at start-up."""


class SimulationError(RuntimeError):
    """SUMO failed or died while a simulation was starting or running."""


class SimulationWarning(RuntimeWarning):
    """An episode ended early: SUMO failed and was restarted (``on_sim_error="restart"``), or the traffic gridlocked."""
