"""The batched update of all agents equals the straightforward per-agent loop (benchmarks/update_cost.py)."""

import importlib.util
import itertools
from pathlib import Path

import numpy as np
import pytest
import torch as th

from sb3_maddpg.common.envs import CueMatchingEnv
from sb3_maddpg.common.torch_layers import StackedLinear
from sb3_maddpg.maddpg import MADDPG, critic_inputs

_spec = importlib.util.spec_from_file_location("update_cost", Path(__file__).parents[1] / "benchmarks" / "update_cost.py")
update_cost = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(update_cost)

# four lights in a row, of two shapes; the neighbours in compass slots (west 3, east 1) for the shared slot critic
CHAIN = dict(
    n_agents=4,
    n_actions=(2, 3, 2, 3),
    n_distractors=(1, 0, 2, 1),
    neighbours=((1,), (0, 2), (1, 3), (2,)),
    neighbour_slots=((1,), (3, 1), (3, 1), (3,)),
)
HETEROGENEOUS = dict(n_agents=3, n_actions=(2, 3, 4), n_distractors=(0, 2, 1))
CRITICS = [
    dict(critic_input=kind, share_critic=share, own_action_head=head)
    for kind, share, head in itertools.product(("joint", "neighbours", "mean-field"), (False, True), (False, True))
]


def _loop_parameters(loop, which: str) -> list[th.Tensor]:
    return [p for m in getattr(loop, which) for p in m.parameters()]


def _assert_batched_update_equals_loop(env_kwargs: dict, policy_kwargs: dict, actor_update: dict | None = None) -> None:
    env = CueMatchingEnv(**env_kwargs)
    # Gradients that are zero up to rounding (a bias before batch normalisation) become lr-sized steps
    # under Adam's default eps; a larger eps keeps them at rounding size, real gradients still dominate
    policy_kwargs = dict(policy_kwargs, optimizer_kwargs=dict(eps=1e-4))
    kwargs = dict(seed=1, policy_kwargs=policy_kwargs, actor_update=actor_update)
    model = MADDPG(env, learning_starts=200, batch_size=64, **kwargs).learn(200)
    loop = update_cost.LoopMADDPG.from_policy(model.policy, **(actor_update or {}))
    for _ in range(3):
        np.random.seed(0)
        th.manual_seed(0)
        model.train(gradient_steps=1, batch_size=64)
        np.random.seed(0)
        th.manual_seed(0)
        loop.update(model.replay_buffer.sample(64))
    # compare through the loop's copy of the batched weights
    copied = update_cost.LoopMADDPG.from_policy(model.policy)
    for which in ("actors", "critics", "actor_targets", "critic_targets"):
        for p_loop, p_batched in zip(_loop_parameters(loop, which), _loop_parameters(copied, which), strict=True):
            assert th.allclose(p_loop, p_batched, atol=1e-5), which
    # the update moved the parameters (the comparison is not vacuous)
    initial = update_cost.LoopMADDPG.from_policy(MADDPG(env, **kwargs).policy)
    for which in ("actors", "critics"):
        assert not all(th.allclose(a, b) for a, b in zip(_loop_parameters(initial, which), _loop_parameters(copied, which)))


@pytest.mark.parametrize("share_critic", [False, True])
@pytest.mark.parametrize("env_kwargs", [dict(n_agents=3), HETEROGENEOUS], ids=["homogeneous", "heterogeneous"])
def test_batched_update_equals_per_agent_loop(share_critic, env_kwargs):
    _assert_batched_update_equals_loop(env_kwargs, dict(share_critic=share_critic))


@pytest.mark.parametrize(
    "critic", CRITICS, ids=["-".join(f"{k}={v}" for k, v in critic.items() if v not in (False, "joint")) for critic in CRITICS]
)
def test_batched_update_equals_per_agent_loop_for_every_critic(critic):
    _assert_batched_update_equals_loop(CHAIN, critic)


@pytest.mark.parametrize("own_action_head", [False, True])
@pytest.mark.parametrize("gradient, other_actions", itertools.product(("gumbel", "expected"), ("buffer", "policy")))
def test_batched_update_equals_per_agent_loop_for_every_actor_objective(gradient, other_actions, own_action_head):
    actor_update = dict(gradient=gradient, other_actions=other_actions)
    _assert_batched_update_equals_loop(HETEROGENEOUS, dict(own_action_head=own_action_head), actor_update)


# Critics that read part of the joint input: neighbours (separate and slot), mean-field, and joint under an own-action head
PARTIAL_READERS = [c for c in CRITICS if c["critic_input"] != "joint" or (c["own_action_head"] and not c["share_critic"])]


@pytest.mark.parametrize(
    "critic",
    PARTIAL_READERS,
    ids=["-".join(f"{k}={v}" for k, v in critic.items() if v not in (False, "joint")) for critic in PARTIAL_READERS],
)
def test_update_that_multiplies_only_what_a_critic_reads_equals_the_loop(critic, monkeypatch):
    # Grid-sized layouts take this path by themselves (a light reads its own and 2-4 neighbours of 16);
    # the chain's critics read more than half of its joint input, so the threshold is raised here.
    monkeypatch.setattr(critic_inputs, "SPARSE_READS", 1.0)
    model = MADDPG(CueMatchingEnv(**CHAIN), policy_kwargs=critic)
    assert model.critic.inputs.read_index is not None
    _assert_batched_update_equals_loop(CHAIN, critic)


# grid4x4's layout: each of 16 lights next to 2-4 others
GRID = tuple(
    tuple(j for j in (i - 4, i + 4, i - 1 if i % 4 else -1, i + 1 if i % 4 != 3 else -1) if 0 <= j < 16) for i in range(16)
)


def test_grid_neighbourhood_critics_multiply_only_what_they_read():
    env = CueMatchingEnv(n_agents=16, neighbours=GRID)
    inputs = MADDPG(env, policy_kwargs=dict(critic_input="neighbours", own_action_head=True)).critic.inputs
    assert inputs.read_index is not None and inputs.read_index.shape[1] < critic_inputs.SPARSE_READS * inputs.joint_features
    joint = MADDPG(env).critic.inputs
    assert joint.read_index is None  # the paper's critic reads everything: the dense product


def test_a_layer_shared_by_every_row_equals_its_copies():
    """One network for every agent (``share_actor``) multiplies every row by a view of its weights: the values
    and gradients of a layer with its weights copied per row."""
    layer = StackedLinear(1, 5, 3)
    x, index = th.randn(4, 8, 5), th.zeros(4, dtype=th.long)
    out = layer(x, index)
    copies = th.matmul(x, layer.weight[index]) + layer.bias[index]
    assert th.allclose(out, copies, atol=1e-6)
    grads = th.autograd.grad(out.pow(2).sum(), [layer.weight, layer.bias])
    reference = th.autograd.grad(copies.pow(2).sum(), [layer.weight, layer.bias])
    for got, expected in zip(grads, reference, strict=True):
        assert th.allclose(got, expected, atol=1e-5)


# The default's networks, and the shared critics whose first layer every agent's gradient updates
THREADED = [
    dict(critic_input="neighbours", share_actor=True, own_action_head=True),
    dict(critic_input="neighbours", share_critic=True, share_actor=True),
    dict(critic_input="joint", share_critic=True),
    dict(critic_input="mean-field", share_critic=True, own_action_head=True),
]


@pytest.mark.parametrize("policy_kwargs", THREADED, ids=["default", "slots", "shared-joint", "shared-mean-field"])
def test_the_update_gives_the_same_bits_on_any_thread_count(policy_kwargs, restore_threads):
    """A training takes one thread less while a validation plays beside it: its update must not depend on the
    count. BLAS splits a long sum between threads (an actor shared by 16 agents sums its gradient over 16 x 512
    rows), and so do torch's reductions to a few values and the accumulation of indexed gradients."""

    def trained(threads: int) -> dict[str, th.Tensor]:
        th.set_num_threads(threads)
        env = CueMatchingEnv(n_agents=16, neighbours=GRID)
        model = MADDPG(env, learning_starts=512, batch_size=512, seed=3, policy_kwargs=policy_kwargs).learn(516)
        adam = {
            f"{net}.{i}.{k}": v
            for net in ("actor", "critic")
            for i, state in getattr(model, net).optimizer.state_dict()["state"].items()
            for k, v in state.items()
        }
        return {**model.policy.state_dict(), **adam}

    one, four = trained(1), trained(4)
    assert one.keys() == four.keys()
    assert [k for k in one if not th.equal(one[k], four[k])] == []
