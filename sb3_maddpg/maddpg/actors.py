"""MADDPG's trained actors on their own: decentralized execution without critics or optimizers.

A saved MADDPG model holds the centralized critics and both optimizers, ten times the actors' size;
executing the policy needs only the actors. :class:`MADDPGActors` keeps those, saves them as a small
tensor file (read back with ``torch.load(weights_only=True)``: no pickled code) and plays the joint
env with SB3's ``predict``. It is the form in which the package ships its pretrained policies.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch as th
from torch import nn

from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.common.utils import write_atomic
from sb3_maddpg.maddpg.policies import MultiAgentActor

FORMAT = "sb3-maddpg-actors/1"
ACTIVATIONS: dict[str, type[nn.Module]] = {cls.__name__: cls for cls in (nn.LeakyReLU, nn.ReLU, nn.Tanh, nn.ELU)}


class MADDPGActors:
    """The greedy joint policy of a trained MADDPG model: every agent's actor on its own observation.

    :param actor: the stacked actors (in evaluation mode)
    :param agent_layout: the agents' observation slices and action counts
    :param net_arch: the actors' hidden layer sizes
    :param activation_fn: the actors' activation
    :param sub_policies: the sub-policy each agent executes (policy ensembles; zeros for K = 1)
    :param metadata: what to keep beside the weights (env settings, training run)
    """

    def __init__(
        self,
        actor: MultiAgentActor,
        agent_layout: AgentLayout,
        net_arch: list[int],
        activation_fn: type[nn.Module],
        sub_policies: th.Tensor,
        metadata: dict[str, Any] | None = None,
    ) -> None:
        self.actor = actor.eval()
        self.agent_layout = agent_layout
        self.net_arch = list(net_arch)
        self.activation_fn = activation_fn
        self.sub_policies = sub_policies.long()
        self.metadata = dict(metadata or {})

    @classmethod
    def from_model(cls, model: Any, metadata: dict[str, Any] | None = None) -> MADDPGActors:
        """The actors of a trained :class:`~sb3_maddpg.MADDPG` model (copied to the CPU).

        :param model: the MADDPG model
        :param metadata: what to keep beside the weights
        """
        policy = model.policy
        if policy.activation_fn.__name__ not in ACTIVATIONS:
            raise ValueError(
                f"cannot export actors with activation {policy.activation_fn.__name__}: use one of {list(ACTIVATIONS)}"
            )
        actor = policy.make_actor().cpu()
        actor.load_state_dict(policy.actor.state_dict())
        return cls(actor, policy.agent_layout, policy.actor_arch, policy.activation_fn, policy.sub_policies.cpu(), metadata)

    def save(self, path: str | Path) -> Path:
        """Write the actors to ``path`` (atomically: a temporary file, then a rename).

        :param path: the file to write (``.pt``)
        """
        layout = self.agent_layout
        state = {
            "format": FORMAT,
            "agent_ids": list(layout.agent_ids),
            "obs_sizes": list(layout.obs_sizes),
            "n_actions": list(layout.n_actions),
            "n_sub_policies": self.actor.n_sub_policies,
            "share": self.actor.share,
            "net_arch": self.net_arch,
            "activation_fn": self.activation_fn.__name__,
            "sub_policies": self.sub_policies,
            "state_dict": self.actor.state_dict(),
            "metadata": self.metadata,
        }
        return write_atomic(path, lambda tmp: th.save(state, tmp))

    @classmethod
    def load(cls, path: str | Path) -> MADDPGActors:
        """Read actors written by :meth:`save`.

        :param path: the ``.pt`` file
        """
        try:
            state = th.load(path, map_location="cpu", weights_only=True)
        except FileNotFoundError:
            raise
        except Exception as exc:  # torch raises many types on a damaged file; all mean the same here
            raise ValueError(f"{path} is not a readable actors file ({type(exc).__name__}): export it again") from exc
        if not isinstance(state, dict) or state.get("format") != FORMAT:
            raise ValueError(f"{path} is not an actors file written by MADDPGActors.save (format {FORMAT})")
        try:
            layout = AgentLayout.from_sizes(state["agent_ids"], state["obs_sizes"], state["n_actions"])
            activation = ACTIVATIONS[state["activation_fn"]]
            actor = MultiAgentActor(layout, state["n_sub_policies"], state["net_arch"], activation, state.get("share", False))
            actor.load_state_dict(state["state_dict"])
        except (KeyError, RuntimeError, TypeError, ValueError) as exc:
            raise ValueError(f"{path} is a damaged actors file ({type(exc).__name__}: {exc}): export it again") from None
        return cls(actor, layout, state["net_arch"], activation, state["sub_policies"], state["metadata"])

    def check_env(self, env: Any) -> None:
        """Raise a ValueError unless ``env`` has the agents these actors were trained on.

        :param env: a joint env (exposing ``agent_layout``)
        """
        if getattr(env, "agent_layout", None) != self.agent_layout:
            raise ValueError(
                f"these actors control {self.agent_layout.n_agents} agents {list(self.agent_layout.agent_ids)[:4]}..., "
                "not this env's: use the network and observation they were trained with"
            )

    def predict(
        self, observation: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True
    ) -> tuple[np.ndarray, None]:
        """Every agent's greedy phase (SB3's ``predict``; the actors are deterministic at execution).

        :param observation: one joint observation or a batch of them
        :param state: unused (no recurrent state)
        :param episode_start: unused
        :param deterministic: unused: the exported policy is always greedy
        """
        obs = th.as_tensor(np.asarray(observation, dtype=np.float32))
        single = obs.ndim == 1
        obs = obs.reshape(-1, self.agent_layout.obs_dim)
        with th.no_grad():
            logits = self.actor(obs, self.sub_policies.expand(obs.shape[0], -1))
        actions = logits.argmax(dim=-1).T.numpy()
        return (actions[0] if single else actions), None
