"""Parameters of the V2V link model and of the fall-back, as frozen dataclasses.

``CommParams`` is one flat record so that a scenario's ``[comm]`` table maps onto it key
for key and every field is sweepable by name (docs/communication.md lists the keys).
Every field is checked when the record is built; ``ParameterError`` names the field, the
value and the rule. Checks that need the simulation step (beacon period and latencies in
whole steps, timeout longer than the beacon period) are in ``CommParams.steps``.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, fields
from typing import Any

from sumo_platoon import limits
from sumo_platoon.errors import ParameterError

LOSS_MODELS: tuple[str, ...] = ("none", "bernoulli", "gilbert_elliott")


@dataclass(frozen=True)
class GilbertElliott:
    """Two-state chain per link, stepped once per beacon: Good -> Bad with ``p_good_bad``,
    Bad -> Good with ``p_bad_good``; a message is lost with ``loss_good`` / ``loss_bad``.

    Stationary P(Bad) = p_gb / (p_gb + p_bg); mean sojourn in Bad = 1 / p_bg messages,
    which is the mean burst length when loss_good = 0 and loss_bad = 1 (Gilbert's model).
    """

    p_good_bad: float
    p_bad_good: float
    loss_good: float = 0.0
    loss_bad: float = 1.0

    def __post_init__(self) -> None:
        for name in ("p_good_bad", "p_bad_good", "loss_good", "loss_bad"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and 0.0 <= value <= 1.0):
                raise ParameterError(f"GilbertElliott.{name} = {value!r}: a probability in [0, 1]")
        if self.p_bad_good == 0.0 and self.p_good_bad > 0.0:
            raise ParameterError("GilbertElliott.p_bad_good = 0: the Bad state would absorb every link")

    @classmethod
    def from_loss_and_burst(cls, loss: float, mean_burst_length: float) -> GilbertElliott:
        """Gilbert's chain (Good loses nothing, Bad loses all) with stationary loss ``loss``
        and mean burst length ``mean_burst_length`` messages."""
        if not (math.isfinite(loss) and 0.0 <= loss < 1.0):
            raise ParameterError(f"loss_probability = {loss!r}: must be in [0, 1)")
        if not (math.isfinite(mean_burst_length) and mean_burst_length >= 1.0):
            raise ParameterError(f"mean_burst_length = {mean_burst_length!r}: must be >= 1 message")
        p_bg = 1.0 / mean_burst_length
        p_gb = loss * p_bg / (1.0 - loss)
        if p_gb > 1.0:
            raise ParameterError(
                f"loss_probability = {loss!r} with mean_burst_length = {mean_burst_length!r}: "
                f"needs P(Good -> Bad) = {p_gb:.3g} > 1; use a longer burst or a smaller loss")
        return cls(p_gb, p_bg, 0.0, 1.0)

    @property
    def stationary_bad(self) -> float:
        total = self.p_good_bad + self.p_bad_good
        return 0.0 if total == 0.0 else self.p_good_bad / total

    @property
    def stationary_loss(self) -> float:
        pb = self.stationary_bad
        return (1.0 - pb) * self.loss_good + pb * self.loss_bad

    @property
    def mean_bad_sojourn(self) -> float:
        return math.inf if self.p_bad_good == 0.0 else 1.0 / self.p_bad_good


@dataclass(frozen=True)
class LinkSteps:
    """The step-dependent parameters, in whole steps (``CommParams.steps``)."""

    beacon_period: int
    latency_min: int
    latency_max: int
    timeout: int
    recovery: int


@dataclass(frozen=True)
class CommParams:
    """The link model and the fall-back of every V2V link in a run.

    Loss: ``loss_model`` "none", "bernoulli" (independent, ``loss_probability``) or
    "gilbert_elliott" (``loss_probability`` is the stationary loss and
    ``mean_burst_length`` the mean run of lost messages, Gilbert's chain; or give all four
    ``ge_*`` fields instead). ``range_loss_start_m`` / ``range_loss_end_m``: an extra loss
    rising linearly from 0 to 1 between the two distances (both or neither).

    Latency on top of the planned delay: uniform on [``latency_min_s``, ``latency_max_s``]
    (equal: constant), rounded up to whole steps (a message that arrives within a step is
    first used at the next one). ``beacon_period_s``: how often each sender broadcasts
    (None: every step).

    Fall-back: a receiver whose message from a needed sender is older than its planned delay
    by more than ``timeout_s`` degrades to the sensor-only CTG law with
    ``degraded_time_gap_s`` (None: the smallest string-stable gap plus
    ``degraded_gap_margin_s``, from ``stability.comm``); the gap opens from the present one
    at ``gap_opening_rate`` s of time gap per s. After ``recovery_s`` of fresh messages
    (every needed message no older than its planned delay plus one beacon period minus one
    step plus the largest latency) the gap closes at ``gap_closing_rate`` to the nominal
    one, and the nominal law takes over. Each switch of law blends the commands over
    ``blend_s`` and moves the command by at most ``transition_jerk_mps3`` per s. While the degraded law has weight, its command is floored by a
    braking floor: Krauss's safe speed with ``safety_gap_m`` and ``safety_decel_mps2``
    (deceleration at most ``max_decel_mps2``).
    """

    loss_model: str = "none"
    loss_probability: float = 0.0
    mean_burst_length: float = 1.0
    ge_p_good_bad: float | None = None
    ge_p_bad_good: float | None = None
    ge_loss_good: float | None = None
    ge_loss_bad: float | None = None
    range_loss_start_m: float | None = None
    range_loss_end_m: float | None = None
    latency_min_s: float = 0.0
    latency_max_s: float = 0.0
    beacon_period_s: float | None = None
    timeout_s: float = 0.5
    recovery_s: float = 3.0
    degraded_time_gap_s: float | None = None
    degraded_gap_margin_s: float = 0.1
    gap_opening_rate: float = 0.2
    gap_closing_rate: float = 0.1
    transition_jerk_mps3: float = 2.5
    blend_s: float = 1.0
    safety_gap_m: float = 2.0
    safety_decel_mps2: float = 4.0
    max_decel_mps2: float = 8.0
    seed: int = 0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in ("loss_model", "seed") or value is None:
                continue
            if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                self._fail(f.name, "must be a finite number")
            reason = limits.check_bounded("CommParams", f.name, value)
            if reason is not None:  # 1e308 s overflowed int(x / step)
                raise ParameterError(reason)
        if self.loss_model not in LOSS_MODELS:
            self._fail("loss_model", f"must be one of {', '.join(LOSS_MODELS)}")
        if not (0.0 <= self.loss_probability < 1.0):
            self._fail("loss_probability", "must be in [0, 1) (1 would never deliver)")
        if self.loss_model == "none" and self.loss_probability != 0.0:
            self._fail("loss_probability", "loss_model 'none' loses nothing; choose 'bernoulli' "
                                           "or 'gilbert_elliott'")
        if self.mean_burst_length < 1.0:
            self._fail("mean_burst_length", "must be >= 1 message")
        ge = [self.ge_p_good_bad, self.ge_p_bad_good, self.ge_loss_good, self.ge_loss_bad]
        if any(v is not None for v in ge):
            if self.loss_model != "gilbert_elliott" or any(v is None for v in ge):
                self._fail("ge_p_good_bad", "the ge_* fields go together (all four) and only with "
                                            "loss_model 'gilbert_elliott'")
        self.chain()  # refuses impossible (loss, burst) pairs now, not at the first step
        ends = (self.range_loss_start_m, self.range_loss_end_m)
        if (ends[0] is None) != (ends[1] is None):
            self._fail("range_loss_start_m", "range_loss_start_m and range_loss_end_m go together")
        if ends[0] is not None and not (0.0 <= ends[0] < ends[1]):
            self._fail("range_loss_end_m", f"need 0 <= range_loss_start_m ({ends[0]}) < range_loss_end_m")
        if not (0.0 <= self.latency_min_s <= self.latency_max_s):
            self._fail("latency_max_s", f"need 0 <= latency_min_s ({self.latency_min_s}) <= latency_max_s")
        if self.beacon_period_s is not None and self.beacon_period_s <= 0:
            self._fail("beacon_period_s", "must be > 0 (or none: every step)")
        for name in ("timeout_s", "blend_s", "gap_opening_rate", "gap_closing_rate", "transition_jerk_mps3",
                     "safety_decel_mps2", "max_decel_mps2"):
            if getattr(self, name) <= 0:
                self._fail(name, "must be > 0")
        if self.safety_gap_m < 0:
            self._fail("safety_gap_m", "must be >= 0")
        if self.recovery_s < 0:
            self._fail("recovery_s", "must be >= 0")
        if self.degraded_time_gap_s is not None and self.degraded_time_gap_s < 0:
            self._fail("degraded_time_gap_s", "must be >= 0 (or none: chosen from the stability analysis)")
        if self.degraded_gap_margin_s < 0:
            self._fail("degraded_gap_margin_s", "must be >= 0")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            self._fail("seed", "must be a whole number >= 0")

    def _fail(self, name: str, rule: str) -> None:
        raise ParameterError(f"CommParams.{name} = {getattr(self, name)!r}: {rule}")

    def chain(self) -> GilbertElliott:
        """The per-link chain every loss model reduces to (Bernoulli: both states lose p)."""
        if self.loss_model == "none":
            return GilbertElliott(0.0, 1.0, 0.0, 0.0)
        if self.loss_model == "bernoulli":
            p = self.loss_probability
            return GilbertElliott(0.0, 1.0, p, p)
        if self.ge_p_good_bad is not None:
            return GilbertElliott(self.ge_p_good_bad, self.ge_p_bad_good, self.ge_loss_good,
                                  self.ge_loss_bad)
        return GilbertElliott.from_loss_and_burst(self.loss_probability, self.mean_burst_length)

    def steps(self, step_s: float) -> LinkSteps:
        """The step-dependent values in whole steps, refused where they are not."""
        if not (math.isfinite(step_s) and step_s > 0):
            raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
        beacon = 1
        if self.beacon_period_s is not None:
            ratio = self.beacon_period_s / step_s
            if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
                self._fail("beacon_period_s", f"must be a whole number (>= 1) of steps of {step_s:g} s")
            beacon = int(round(ratio))
        lat_min = math.ceil(self.latency_min_s / step_s - 1e-9)
        lat_max = math.ceil(self.latency_max_s / step_s - 1e-9)
        timeout = math.floor(self.timeout_s / step_s + 1e-9)
        if timeout < beacon + lat_max:
            self._fail("timeout_s", f"is {timeout} steps of {step_s:g} s, shorter than one beacon period "
                                    f"plus the largest latency ({beacon} + {lat_max} steps): every "
                                    f"receiver would degrade on a perfect link")
        return LinkSteps(beacon, lat_min, lat_max, timeout, math.ceil(self.recovery_s / step_s - 1e-9))


COMM_KEYS: tuple[str, ...] = tuple(f.name for f in fields(CommParams))
_DEFAULTS: dict[str, Any] = {f.name: f.default for f in fields(CommParams)}


def _check_type(where: str, key: str, value: Any) -> None:
    """A ``[comm]`` value of the wrong kind (a string where a number belongs, "none" for a
    field that has no "unset"), refused with its key: CommParams' own bounds would fail on
    the comparison, with a message that names neither the key nor the value."""
    default = _DEFAULTS[key]
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ParameterError(f"{where}: CommParams.{key} = {value!r}: must be a string")
        return
    if value is None and default is None:
        return
    whole = isinstance(default, int) and not isinstance(default, float)
    number = isinstance(value, int) if whole else isinstance(value, (int, float))
    if isinstance(value, bool) or not number:
        kind = "a whole number" if whole else "a number"
        unset = ' or "none" (unset)' if default is None else ""
        raise ParameterError(f"{where}: CommParams.{key} = {value!r}: must be {kind}{unset}")


def comm_params_from_dict(table: dict[str, Any], where: str = "[comm]") -> CommParams:
    """A scenario's ``[comm]`` table as ``CommParams``; unknown keys refused with a suggestion.

    The string "none" stands for None in the optional fields (TOML has no null).
    """
    if not isinstance(table, dict):
        raise ParameterError(f"{where}: must be a table of keys, got {type(table).__name__}")
    unknown = [k for k in table if k not in COMM_KEYS]
    if unknown:
        key = unknown[0]
        close = difflib.get_close_matches(key, COMM_KEYS, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else f"; known keys: {', '.join(COMM_KEYS)}"
        raise ParameterError(f"{where}: unknown key {key!r}{hint}")
    values = {k: (None if v == "none" and _DEFAULTS[k] is None else v) for k, v in table.items()}
    for key, value in values.items():  # before CommParams compares them with its bounds
        _check_type(where, key, value)
    try:
        return CommParams(**values)
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from exc
    except TypeError as exc:  # e.g. a string where a number belongs, caught by the comparisons
        raise ParameterError(f"{where}: {exc}") from exc
