"""What the slot controller needs from the link model: which terms age, and their offsets.

Two pure functions for ``core.control.SlotController`` (docs/communication.md,
"Integration surface"); nothing here changes the controller:

- ``communicated_terms``: which terms of a role's layout read a message (and so age with
  the link from that target), and which are sensed;
- ``aged_offsets``: the controller's planned history offsets moved back by each term's
  extra age, for ``StateHistory.take`` (the history keeps every sample up to
  ``capacity - 1`` steps old at a fixed offset below the newest, so an x-step older sample
  is ``x * row_size`` lower).
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.core.history import ACCEL
from sumo_platoon.errors import ParameterError

OWN = 0


def communicated_terms(target: np.ndarray, quantity: np.ndarray, law: str,
                       leader_is_predecessor: bool = False) -> np.ndarray:
    """Bool per term of a role (``RowLayout.target``, ``.quantity``): True where it is read
    from a message.

    Sensed: the own vehicle's terms and the predecessor's (target 1) position and speed.
    Communicated: every acceleration of another vehicle; every term of targets >= 2 of a
    CTG role (its j >= 2 predecessors); every term of a CS role's leader (target 2) unless
    the leader is the predecessor, in which case its position and speed are sensed.
    """
    target = np.asarray(target)
    quantity = np.asarray(quantity)
    if law not in ("ctg", "cs", "cruise"):
        raise ParameterError(f"law {law!r}: must be 'ctg', 'cs' or 'cruise'")
    other = target != OWN
    far = target >= 2
    if law == "cs" and leader_is_predecessor:
        far = np.zeros_like(far)
    return other & ((quantity == ACCEL) | far)


def aged_offsets(planned: np.ndarray, planned_steps: np.ndarray, link: np.ndarray,
                 extra_age_steps: np.ndarray, row_size: int, capacity: int) -> np.ndarray:
    """Offsets of the samples each term reads with its link's extra age.

    ``planned``/``planned_steps``: the controller's offsets and delays in steps (any shape);
    ``link``: the link slot of each term (-1: sensed, never aged); ``extra_age_steps``: the
    ``LinkTable.advance`` result. A look-up that would reach past the history is held at its
    oldest sample (``capacity - 1`` steps): the history must be sized for the largest
    planned delay plus the clamp of docs/communication.md, so that this never binds where
    the nominal law still has weight.
    """
    x = np.where(link >= 0, extra_age_steps[np.maximum(link, 0)], 0)
    x = np.minimum(x, capacity - 1 - np.asarray(planned_steps))
    if np.any(x < 0):
        raise ParameterError("a planned delay already exceeds the history")
    return planned - x * row_size
