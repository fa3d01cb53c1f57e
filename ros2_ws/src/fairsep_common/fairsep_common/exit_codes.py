"""Process exit codes: one meaning for every fairsep executable (table in docs/ros.md).

ROS-free. Nodes and command-line tools exit with these, so a script (or the ``scenario`` runner)
can tell bad input from a missing peer, a cut-short flight or a Ctrl-C without reading logs.
"""

from __future__ import annotations

__all__ = [
    "EXIT_FAILED",
    "EXIT_INCOMPLETE",
    "EXIT_INTERRUPTED",
    "EXIT_INVALID_INPUT",
    "EXIT_OK",
    "EXIT_REFUSED",
]

#: Done: the work was completed (a node that serves until stopped: stopped by SIGINT/SIGTERM).
EXIT_OK = 0
#: Failed: the work ran but its result is not usable (uncertified design, messages lost, a
#: process of the run failed).
EXIT_FAILED = 1
#: Bad input: an argument, parameter or file is unknown, malformed or out of range; nothing ran.
EXIT_INVALID_INPUT = 2
#: Refused: the input was fine but the surroundings were not (no controller discovered, another
#: simulation in the ROS domain, no controller answered).
EXIT_REFUSED = 3
#: Incomplete: the flight ended early or its record is partial (the controller departed, a
#: bag cut short or damaged, states without commands).
EXIT_INCOMPLETE = 4
#: Interrupted by SIGINT/SIGTERM before the work was done (128 + SIGINT, the shell convention).
EXIT_INTERRUPTED = 130
