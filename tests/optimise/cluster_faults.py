"""A test plugin for the Dask fault tests: an objective whose evaluation kills its own process.

The stage ``killer`` (after ``blend``) sends SIGKILL to the process evaluating
it when a blend factor is in [0.9, 0.95) (a candidate that crashes its
worker, as a segfault in a compiled kernel would); elsewhere the objective
``killer_quadratic`` is the stand-in's squared distance from
``synthetic.STANDIN_OPTIMUM``. Only for Dask workers: it would kill a pool
worker or the test process too.
"""

from __future__ import annotations

import os
import signal

import numpy as np
from synthetic import STANDIN_OPTIMUM

from hullblend.optimise.registry import Objective, Stage, register_objective, register_stage

#: Blend factors in [KILL_LOW, KILL_HIGH) kill the evaluating process.
KILL_LOW, KILL_HIGH = 0.9, 0.95


def _killer(ctx: dict, study) -> None:
    a = np.asarray(ctx["decoded"]["alpha"])[1:, 0]
    if np.any((a >= KILL_LOW) & (a < KILL_HIGH)):
        os.kill(os.getpid(), signal.SIGKILL)
    ctx["killer"] = float(np.sum((a - STANDIN_OPTIMUM) ** 2))


register_stage(Stage("killer", _killer, after=("blend",)))
register_objective(Objective("killer_quadratic", ("killer",), lambda ctx, spec, study: ctx["killer"],
                             doc="the stand-in's quadratic; SIGKILLs its process for a factor in [0.9, 0.95)"))
