"""MADDPG's grouped settings: how rollouts explore, and what the actors' and the critics' updates use.

Each group is a small frozen dataclass; MADDPG takes it or a dict of its fields (as YAML gives it):
``MADDPG(env, exploration=dict(fraction=0.8, initial_eps=1.0), actor_update=dict(gradient="expected"))``.
Models saved by sb3-maddpg 0.1.0 hold these settings as flat attributes (``noise_std``,
``actor_gradient``, ...); :func:`upgrade_flat_settings` moves them into their groups when such a model loads.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import numbers
from collections.abc import Collection, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar, TypeVar

from sb3_maddpg.maddpg.objectives import ACTOR_OBJECTIVES, CRITIC_LOSSES, OTHER_ACTIONS

ROLLOUT_ACTIONS = ("sample", "greedy")
Settings = TypeVar("Settings", "Exploration", "ActorUpdate", "CriticUpdate")


def _check_choice(name: str, value: Any, choices: Collection[str]) -> None:
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r}")


def _is_number(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


@dataclass(frozen=True)
class Exploration:
    """How rollouts explore (Table 1: the noise layer alone).

    :param rollout_actions: ``"sample"``: each agent's rollout phase is a sample of its softmax policy
        (Gumbel noise, as Lowe et al.) plus the noise layer; ``"greedy"``: its argmax plus the noise
        layer, as the paper's noise layer alone explores (with random actions, those explore instead)
    :param noise_std: standard deviation sigma of the exploration noise layer
    :param fraction: fraction of the training over which the probability of a random action falls
        from ``initial_eps`` to ``final_eps`` (SB3 DQN's schedule)
    :param initial_eps: initial probability that an agent takes a uniformly random action instead of
        its actor's in a rollout step, independently per agent (0: never, Table 1)
    :param final_eps: final probability of a random action
    """

    group: ClassVar[str] = "exploration"
    rollout_actions: str = "sample"
    noise_std: float = 0.01
    fraction: float = 0.0
    initial_eps: float = 0.0
    final_eps: float = 0.0

    def __post_init__(self) -> None:
        _check_choice("exploration.rollout_actions", self.rollout_actions, ROLLOUT_ACTIONS)
        if not (_is_number(self.noise_std) and self.noise_std >= 0):
            raise ValueError(f"exploration.noise_std must be a finite number >= 0, got {self.noise_std!r}")
        for name in ("fraction", "initial_eps", "final_eps"):
            value = getattr(self, name)
            if not (_is_number(value) and 0.0 <= value <= 1.0):
                raise ValueError(f"exploration.{name} must be a number in [0, 1], got {value!r}")


@dataclass(frozen=True)
class ActorUpdate:
    """What the actors' update ascends: Q_i(x, a_1, ..., mu_i(o_i), ..., a_N) (eq. (5), (7)).

    :param gradient: how an actor's discrete action is differentiated: ``"gumbel"``, the straight-through
        Gumbel-softmax sample (Lowe et al.'s relaxation), or ``"expected"``, the exact gradient of
        ``sum_k softmax(logits)_k Q_i(x, ..., k, ...)`` over agent i's phases k (see
        :data:`~sb3_maddpg.maddpg.objectives.ACTOR_OBJECTIVES`)
    :param other_actions: what the other agents play in agent i's actor loss: ``"buffer"``, their
        actions in the replay buffer (Lowe et al.), or ``"policy"``, their current actors' greedy
        actions, so that each actor learns a best response to the others' policies of now rather than
        to the old and random ones the buffer holds
    :param delay: the actors and the target networks are updated every ``delay`` gradient steps, the critics
        every step (TD3's ``policy_delay``; 1: every step, Table 1)
    """

    group: ClassVar[str] = "actor_update"
    gradient: str = "gumbel"
    other_actions: str = "buffer"
    delay: int = 1

    def __post_init__(self) -> None:
        _check_choice("actor_update.gradient", self.gradient, ACTOR_OBJECTIVES)
        _check_choice("actor_update.other_actions", self.other_actions, OTHER_ACTIONS)
        if not (isinstance(self.delay, numbers.Integral) and not isinstance(self.delay, bool) and self.delay >= 1):
            raise ValueError(f"actor_update.delay must be an integer >= 1, got {self.delay!r}")


@dataclass(frozen=True)
class CriticUpdate:
    """What the critics' update fits: y_i = r_c r_i + gamma Q'_i(x', mu'_1(o'_1), ..., mu'_N(o'_N)) (eq. (6)).

    :param loss: ``"mse"`` (the paper's squared TD error) or ``"huber"`` (smooth L1, as SB3's DQN):
        bounds the pull of the huge TD errors of a congested network on the critics
    :param reward_scale: r_c, the factor applied to rewards in the critic targets
    :param shared_reward: train every agent on the team reward instead of ``info["agent_rewards"]``
    """

    group: ClassVar[str] = "critic_update"
    loss: str = "mse"
    reward_scale: float = 1.0
    shared_reward: bool = False

    def __post_init__(self) -> None:
        _check_choice("critic_update.loss", self.loss, CRITIC_LOSSES)
        if not (_is_number(self.reward_scale) and self.reward_scale > 0):
            raise ValueError(f"critic_update.reward_scale must be a finite number > 0, got {self.reward_scale!r}")
        if not isinstance(self.shared_reward, bool):
            raise ValueError(f"critic_update.shared_reward must be True or False, got {self.shared_reward!r}")


def settings_of(cls: type[Settings], value: Settings | Mapping[str, Any] | None) -> Settings:
    """A settings group from what MADDPG was given: the group itself, a dict of its fields, or None (the defaults).

    :param cls: the group's class
    :param value: the group, a dict of some of its fields, or None
    """
    if value is None:
        return cls()
    if isinstance(value, cls):
        return value
    fields = [f.name for f in dataclasses.fields(cls)]
    if not isinstance(value, Mapping):
        raise ValueError(f"{cls.group} must be a dict of {', '.join(fields)} (or a {cls.__name__}), got {value!r}")
    for key in value:
        if key not in fields:
            close = difflib.get_close_matches(str(key), fields, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else f": use {', '.join(fields)}"
            raise ValueError(f"{cls.group} has no setting {key!r}{hint}")
    return cls(**value)


# sb3-maddpg 0.1.0's flat MADDPG attribute -> (its group, its field there)
FLAT_SETTINGS: dict[str, tuple[type[Exploration | ActorUpdate | CriticUpdate], str]] = {
    "rollout_actions": (Exploration, "rollout_actions"),
    "noise_std": (Exploration, "noise_std"),
    "exploration_fraction": (Exploration, "fraction"),
    "exploration_initial_eps": (Exploration, "initial_eps"),
    "exploration_final_eps": (Exploration, "final_eps"),
    "actor_gradient": (ActorUpdate, "gradient"),
    "other_actions": (ActorUpdate, "other_actions"),
    "critic_loss": (CriticUpdate, "loss"),
    "reward_scale": (CriticUpdate, "reward_scale"),
    "shared_reward": (CriticUpdate, "shared_reward"),
}


def flat_settings_by_group(values: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """0.1.0's flat settings among ``values`` (a model's attributes, a run's recorded hyperparameters), by
    the group they moved to: ``{"actor_gradient": "expected"}`` -> ``{"actor_update": {"gradient": "expected"}}``.

    :param values: names -> values, flat settings among them or not
    """
    groups: dict[str, dict[str, Any]] = {}
    for name, value in values.items():
        if name in FLAT_SETTINGS:
            cls, field = FLAT_SETTINGS[name]
            groups.setdefault(cls.group, {})[field] = value
    return groups


def upgrade_flat_settings(attributes: dict[str, Any]) -> None:
    """Move 0.1.0's flat settings among a model's attributes (a loaded model's, ``load``'s keywords) into their groups.

    :param attributes: the model's ``__dict__``, changed in place
    """
    changes = flat_settings_by_group(attributes)
    for name in [key for key in attributes if key in FLAT_SETTINGS]:
        del attributes[name]
    for cls in (Exploration, ActorUpdate, CriticUpdate):
        group = settings_of(cls, attributes.get(cls.group))
        attributes[cls.group] = dataclasses.replace(group, **changes.get(cls.group, {}))
