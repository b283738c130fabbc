"""Stopping a training whose weights turn non-finite, before it saves them.

Out-of-range hyperparameters are refused before a run starts (:func:`sb3_maddpg.config.check_values`);
in-range ones can still diverge (huge rewards, an unstable learning rate). A diverged policy only
plays garbage, and a checkpoint of it cannot be resumed into anything better, so the weights are
checked every :data:`CHECK_EVERY` decisions, before every checkpoint and before the final model is
saved: :class:`TrainingDiverged` stops the run with the last good checkpoint kept.
"""

from __future__ import annotations

import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback

CHECK_EVERY = 1000  # decisions between checks: cheap against the gradient steps in between


class TrainingDiverged(FloatingPointError):
    """A training's weights became NaN or infinite."""


def non_finite_parameters(model: BaseAlgorithm) -> list[str]:
    """Names of the policy's parameters that hold a NaN or an infinity.

    :param model: the SB3 model
    """
    named = list(model.policy.named_parameters())
    if not named:
        return []
    norms = th._foreach_norm([p.detach() for _, p in named])  # one fused pass over every tensor
    finite = th.isfinite(th.stack(norms))
    return [] if bool(finite.all()) else [name for (name, _), ok in zip(named, finite.tolist()) if not ok]


def check_finite(model: BaseAlgorithm, where: str) -> None:
    """Raise :class:`TrainingDiverged` if any weight of the model is not finite.

    :param model: the SB3 model
    :param where: what the run was about to do, and what it keeps, for the message
    """
    bad = non_finite_parameters(model)
    if bad:
        shown = ", ".join(bad[:3]) + (f" and {len(bad) - 3} more" if len(bad) > 3 else "")
        raise TrainingDiverged(
            f"the training diverged after {model.num_timesteps} timesteps: {shown} became NaN or infinite; {where} "
            "(lower the learning rate or the reward scale)"
        )


class StopOnDivergence(BaseCallback):
    """Checks the weights every ``every`` SB3 timesteps, when a rollout starts (after the gradient steps).

    :param every: SB3 timesteps between checks
    :param where: what the run keeps when it stops, for the message
    """

    def __init__(self, every: int, where: str) -> None:
        super().__init__()
        self.every = every
        self.where = where
        self._next = every

    def _on_rollout_start(self) -> None:
        if self.model.num_timesteps >= self._next:
            check_finite(self.model, self.where)
            self._next = self.model.num_timesteps + self.every

    def _on_step(self) -> bool:
        return True
