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
    """Offsets of the samples each term reads with its link's extra age (a new array).

    ``planned``/``planned_steps``: the controller's offsets and delays in steps (any shape);
    ``link``: the link slot of each term (-1: sensed, never aged); ``extra_age_steps``: the
    ``LinkTable.advance`` result. A look-up that would reach past the history is held at its
    oldest sample (``capacity - 1`` steps): the history must be sized for the largest
    planned delay plus the clamp of docs/communication.md, so that this never binds where
    the nominal law still has weight. ``AgedLookups`` does the same per step with work in
    proportion to the communicated terms only.
    """
    ages = AgedLookups(planned, planned_steps, link, row_size, capacity)
    return ages(extra_age_steps).copy()


class AgedLookups:
    """``aged_offsets`` planned once per layout: per step one gather of the links' ages at
    the communicated terms, one clip, one scatter into a reused array."""

    def __init__(self, planned: np.ndarray, planned_steps: np.ndarray, link: np.ndarray,
                 row_size: int, capacity: int):
        planned = np.asarray(planned)
        steps = np.broadcast_to(np.asarray(planned_steps), planned.shape)
        link = np.broadcast_to(np.asarray(link), planned.shape)
        self._planned = planned.ravel().copy()
        self._at = np.flatnonzero(link.ravel() >= 0)
        self._link = link.ravel()[self._at].astype(np.intp)
        self._room = (capacity - 1 - steps.ravel()[self._at]).astype(np.int64)
        if np.any(self._room < 0) or np.any(steps > capacity - 1):
            raise ParameterError("a planned delay already exceeds the history")
        self._row_size = int(row_size)
        self._out = self._planned.copy()
        self._shape = planned.shape

    def __call__(self, extra_age_steps: np.ndarray) -> np.ndarray:
        """The aged offsets (the returned array is reused by the next call)."""
        x = np.minimum(extra_age_steps[self._link], self._room)
        self._out[self._at] = self._planned[self._at] - x * self._row_size
        return self._out.reshape(self._shape)
