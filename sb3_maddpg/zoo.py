"""rl-baselines3-zoo entry point with MADDPG registered in its ALGOS table.

rl-zoo3's own ``python -m rl_zoo3.train`` only accepts the algorithms of its ALGOS table, which
it checks before importing ``--gym-packages``; this module registers MADDPG first (the pattern
rl-zoo3 documents for SBX) and then runs rl-zoo3's trainer with the same arguments::

    python -m sb3_maddpg.zoo --algo maddpg --env sb3_maddpg/tiny-v0 --gym-packages sb3_maddpg \\
        --conf-file configs/maddpg.yml --eval-freq -1

libsumo runs one simulation per process: give ``--eval-freq -1``, or ``--vec-env subproc`` so that
the training and evaluation envs get a process each. rl-zoo3's hyperparameter search (``-optimize``)
samples MADDPG's settings with :func:`sb3_maddpg.tune.zoo_sampler`; it evaluates each trial on an env of
its own, so it needs ``--vec-env subproc``.
"""

from __future__ import annotations

from typing import Any


def register() -> None:
    """Add MADDPG to rl-zoo3's ALGOS table (needs the ``zoo`` extra: ``pip install sb3-maddpg[zoo]``)."""
    try:
        import rl_zoo3
        import rl_zoo3.exp_manager
        import rl_zoo3.hyperparams_opt
        import rl_zoo3.train
    except ImportError as exc:
        raise ImportError("rl-zoo3 is not installed: pip install 'sb3-maddpg[zoo]'") from exc
    from sb3_maddpg.maddpg import MADDPG
    from sb3_maddpg.tune import zoo_converter, zoo_sampler

    rl_zoo3.ALGOS["maddpg"] = MADDPG
    # exp_manager imported these tables by name: the same dicts, so adding to them is enough
    rl_zoo3.hyperparams_opt.HYPERPARAMS_SAMPLER["maddpg"] = zoo_sampler
    rl_zoo3.hyperparams_opt.HYPERPARAMS_CONVERTER["maddpg"] = zoo_converter
    rl_zoo3.train.ALGOS = rl_zoo3.ALGOS
    rl_zoo3.exp_manager.ALGOS = rl_zoo3.ALGOS
    manager = rl_zoo3.exp_manager.ExperimentManager
    if not getattr(manager, "_sb3_maddpg_patched", False):
        preprocess = manager._preprocess_hyperparams

        def without_validation(self: Any, hyperparams: dict[str, Any]) -> Any:
            # Our `validation` key is sb3-maddpg train's model selection; rl-zoo3 selects with its own
            # --eval-freq, and would pass the key to the model's constructor. rl-zoo3 gives the
            # constructor its own --device, so an entry's `device` would be passed twice.
            return preprocess(self, {k: v for k, v in hyperparams.items() if k not in ("validation", "device")})

        manager._preprocess_hyperparams = without_validation
        manager._sb3_maddpg_patched = True


def main() -> None:
    """Run rl-zoo3's ``train`` with MADDPG registered."""
    register()
    import rl_zoo3.train

    rl_zoo3.train.train()


if __name__ == "__main__":
    main()
