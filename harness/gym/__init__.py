"""The harness's cases as Gymnasium environments (the optional extra ``gym``: ``pip install -e '.[gym]'``).

Importing this package registers ``aapf/GustTrack-v0`` (:class:`harness.gym.env.GustTrackEnv`)::

    import gymnasium
    import harness.gym  # registers the environment
    env = gymnasium.make("aapf/GustTrack-v0", scenario="scenarios/lateral.yaml", aircraft="zagi")

or, without the import, ``gymnasium.make("harness.gym:aapf/GustTrack-v0", ...)`` (Gymnasium imports the
module before the ``:``). The only package of the harness that imports gymnasium: docs/gym.md.
"""

from __future__ import annotations

import gymnasium

from harness.gym.env import GustTrackEnv

__all__ = ["ENV_ID", "GustTrackEnv"]

ENV_ID = "aapf/GustTrack-v0"

if ENV_ID not in gymnasium.registry:
    # one step is one controller update; the episode's length is the scenario's, so no TimeLimit here
    gymnasium.register(id=ENV_ID, entry_point="harness.gym.env:GustTrackEnv", disable_env_checker=False)
