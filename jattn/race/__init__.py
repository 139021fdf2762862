"""The learners' race (``compare-learners``, ``tune-learners``, Fig. 8) as an engine, and the
random streams of the learners' statistical worlds.

- ``course``: one seed's people, Nico's points and the held-out test (``build``);
- ``learner``: the ``Learner`` protocol, the ``Lane`` a learner runs in, its registry ``Entry``;
- ``learners/``: the active, passive and reinforcement learners, one module each;
- ``registry``: every learner under one name, its parameters and checkpoints;
- ``engine``: a learner on a course in a setting, scored at its checkpoints;
- ``control``: the 2x2 control (data x learner);
- ``experience``: the units a curve is stated in (her gaze events, her time);
- ``streams``: every named random stream of the race and of ``jattn active``.

**What a learner receives** is what Nico perceives, never the simulator's state: her head pose
as Nico's tracker reports it, her face where Nico found it, toys where Nico's stereo put them.
Her true seat, her toy and the toys' true places decide what she does and score the answers.
"""
