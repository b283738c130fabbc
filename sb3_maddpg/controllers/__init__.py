"""Rule-based controllers: fixed-time, max-pressure, random."""

from sb3_maddpg.controllers.rule_based import (
    CONTROLLERS,
    FixedTimeController,
    MaxPressureController,
    RandomController,
    RuleBasedController,
)

__all__ = ["CONTROLLERS", "FixedTimeController", "MaxPressureController", "RandomController", "RuleBasedController"]
