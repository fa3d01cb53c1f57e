"""Compile the numba kernels of the installed workspace into their on-disk caches.

``tools/setup.sh`` runs this after a colcon build: the simulator node's compiled plant and the
Monte Carlo batch kernel are ``numba.njit(cache=True)``, and the first process that calls them
after a build compiles them (measured on the 2-core CI host: a 2 s linear flight took 49 s cold,
11 s warm; the batch kernel about a minute more). Compiling here, once per build, is what a
compiled language's build step does; every later process (``make run``, the nodes the tests
start, ``montecarlo``) loads the kernels from the cache. ROS-free: the nodes fly the same
compiled functions through :class:`fairsep_sim.core.simulation.Simulation`.

Usage: ``python tools/warm_kernels.py`` (with the workspace sourced).
"""

from __future__ import annotations

import sys
import time

from fairsep_control.core.design_source import synthesise_named_design
from fairsep_montecarlo.batch_case import BatchCase
from fairsep_montecarlo.batch_flight import fly_batch
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import simulate_closed_loop

#: (scenario, design) of each plant the nodes fly: the nonlinear vehicle and a linear plant.
FLIGHTS = (("separation-nonlinear", "default"), ("paper-3.2-linear-uncertain", "paper-3.2-disk"))
#: Sim time of each warm-up flight [s] (a few steps compile everything a step calls).
DURATION_S = 0.05


def main() -> int:
    started = time.monotonic()
    for scenario_name, design_name in FLIGHTS:
        design = synthesise_named_design(design_name)
        scenario = load_scenario(scenario_name)
        simulate_closed_loop(scenario, design, duration_s=DURATION_S, separation_time_s=0.02)
        fly_batch(BatchCase(scenario_name, design, duration_s=DURATION_S), {}, n_runs=1)
    print(f"fairsep setup: numba kernels compiled in {time.monotonic() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
