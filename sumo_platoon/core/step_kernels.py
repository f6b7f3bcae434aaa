"""The fleet's step as compiled stages on plain arrays: remember, decide, shape, actuate.

Each stage is a small function on the fleet's per-slot arrays (``core/fleet.py`` holds
them; a slot is a vehicle), compiled by numba (``core/jit.py``) and tested alone
(tests/test_core_step_kernels.py). ``Fleet.step`` gathers its arrays and makes two
calls: ``remember`` (what SUMO realised, into the history) and ``shape_and_actuate``
(the slot controller's laws, ``_weighted_sum``, then every limiter in the order of
``LIMITERS`` and the actuation lag); with a link model, whose braking ceiling Python
computes from the law's command, the law is a call of its own before it
(``weighted_sum``). One call from Python runs a pipeline: numba
inlines the stages into it (``inline="always"``: each stage is called once there), without
Python's cost per call, which was the whole cost of the numpy step at small fleets (about
40 numpy calls of 0.5-1.5 us each on arrays of 16; docs/performance.md). The helpers
``_min``, ``_max`` and ``_sign``, called at some 30 places, are compiled once each and
left to LLVM to inline: inlined by numba, each call site copied their IR and typed it
again, a third of the first compile.

The arithmetic is the numpy step's, in its order, operation for operation: the same
sequential sums (``einsum`` over a layout's slots and ``np.add.reduce`` over a
transition's targets both add in index order), ``np.minimum``/``np.maximum``'s NaN rule
(``_min``/``_max``: a NaN wins, as a slot no law drives carries NaN through the limiters),
squares as products. The paper's reproduction is equal to the numpy step's to the bit.

Positions are the fleet's odometers; ``ahead`` is the slot of the vehicle ahead (-1: none);
``link`` the front-to-front distance minus the odometer difference (core/fleet.py).
"""

from __future__ import annotations

import math

import numpy as np

from sumo_platoon.core.jit import njit

# The constants of core/fleet_safety.py and core/authority.py, copied: numba freezes a global
# into the compiled code, and its on-disk cache is invalidated only by an edit of this
# file, so an import from there would keep a stale value after an edit there
# (tests/test_core_step_kernels.py checks that they agree).
EMERGENCY_TTC_S = 3.0
EMERGENCY_GAP_M = 2.0
STOP_DECEL_MPS2 = 1.5
STOP_SHORT_M = 0.1
CRUISE_ACCEL_MPS2 = 1.5
OVERSPEED_DECEL_MPS2 = 1.0
OVERRULE_TOLERANCE_MPS = 1e-3

# shape: the limiters in the order they act on the law's command (shape_and_actuate)
LIMITERS = (
    "cruise_pace",  # a head on a free road slows at most CRUISE_ACCEL_MPS2
    "transition",  # hidden gaps, jerk and accel bounds of a CAV changing role
    "braking_ceiling",  # Krauss's safe speed under the sensor-only law (outside transitions)
    "collision_braking",  # a CAV closing fast on the vehicle ahead brakes at least so
    "stop_braking",  # a CAV with a stop ahead brakes for it
    "merge_cap",  # a CAV opening a gap for a merger
    "accel_bounds",  # its vType's decel and accel
    "top_speed",  # its top speed, as a bound on the command
)

# The fleet's per-slot float arrays the pipelines read, as the rows of one (13, capacity)
# table (core/fleet_slots.py; each array is a view of its row): one argument per call
# instead of thirteen, as numba's dispatcher types and unboxes every argument of every
# call (about 0.1 us each, more on the caches SUMO's step left cold)
SLOT_ROWS = ("odometer_m", "speed_mps", "link_m", "length_m", "max_accel", "_neg_max_decel",
             "max_speed", "_top_speed_factor", "_accel_to_speed", "_accel",
             "_command_to_speed", "_next", "_prev_speed")
(POSITION_ROW, SPEED_ROW, LINK_ROW, LENGTH_ROW, MAX_ACCEL_ROW, NEG_MAX_DECEL_ROW,
 MAX_SPEED_ROW, TOP_FACTOR_ROW, ACCEL_TO_SPEED_ROW, ACCEL_ROW, COMMAND_TO_SPEED_ROW,
 NEXT_ROW, PREVIOUS_SPEED_ROW) = range(13)


@njit
def _min(a, b):
    """np.minimum of two floats: a NaN on either side wins."""
    if a != a or b != b:
        return a + b
    return a if a <= b else b


@njit
def _max(a, b):
    """np.maximum of two floats: a NaN on either side wins."""
    if a != a or b != b:
        return a + b
    return a if a >= b else b


@njit
def _sign(x):
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    if x == 0.0:
        return 0.0
    return x  # NaN


# -- remember --------------------------------------------------------------------------
@njit(inline="always")
def overrule_check(speed, told, commanded, off):
    """The sensed speeds against what was told at the last step (``core/authority.py``):
    counts each slot told (``commanded``) and marks those SUMO overruled, off the command
    by more than the tolerance (``off``); returns (how many were told, how many
    overruled). Only when some were does ``overruled_slots`` say which."""
    n_sent = 0
    n_off = 0
    for s in range(told.size):
        o = False
        if math.isfinite(told[s]):
            n_sent += 1
            commanded[s] += 1
            o = abs(speed[s] - told[s]) > OVERRULE_TOLERANCE_MPS
            if o:
                n_off += 1
        off[s] = o
    return n_sent, n_off


@njit
def overruled_slots(off, speed, previous_speed, step_s, told, max_decel, overruled,
                    emergencies, slots, told_at, accel_at, emergency):
    """The slots ``overrule_check`` marked (``off``), counted (``overruled``), into
    ``slots``, with what they were told (``told_at``), the acceleration SUMO realised
    (``accel_at``) and whether they braked past their deceleration (``emergency``, counted
    in ``emergencies``); the four are as long as ``off`` has marks (the caller allocates
    them: an allocation here would cost its typing at the first compile)."""
    k = 0
    for s in range(off.size):
        if not off[s]:
            continue
        slots[k] = s
        told_at[k] = told[s]
        a = (speed[s] - previous_speed[s]) / step_s
        accel_at[k] = a
        overruled[s] += 1
        e = -a > max_decel[s] + 1e-9
        emergency[k] = e
        if e:
            emergencies[s] += 1
        k += 1


@njit(inline="always")
def sensed_accel(speed, previous_speed, step_s, accel):
    """(v[k] - v[k-1]) / dt of every slot, into ``accel``."""
    for s in range(speed.size):
        accel[s] = (speed[s] - previous_speed[s]) / step_s


@njit(inline="always")
def history_row(rows, row, capacity, position, speed, accel, known, known_accel):
    """One time row of the history (``core/history.py``'s (2 capacity, 3, n) buffer),
    written at ``row`` and ``row + capacity``; ``known`` slots carry ``known_accel``
    (communicated) instead of the sensed acceleration."""
    n = position.size
    for s in range(n):
        rows[row, 0, s] = position[s]
        rows[row, 1, s] = speed[s]
        rows[row, 2, s] = accel[s]
    for k in range(known.size):
        rows[row, 2, known[k]] = known_accel[k]
    for q in range(3):
        for s in range(n):
            rows[row + capacity, q, s] = rows[row, q, s]


@njit
def remember(slot_table, step_s, told, commanded, off, rows, row, capacity, known,
             known_accel):
    """The stage before the laws: the overrule check, the sensed accelerations, the
    history's new row; returns ``overrule_check``'s counts. ``slot_table``: the fleet's
    per-slot rows (``SLOT_ROWS``)."""
    speed, previous_speed = slot_table[SPEED_ROW], slot_table[PREVIOUS_SPEED_ROW]
    accel, position = slot_table[ACCEL_ROW], slot_table[POSITION_ROW]
    counts = overrule_check(speed, told, commanded, off)
    sensed_accel(speed, previous_speed, step_s, accel)
    history_row(rows, row, capacity, position, speed, accel, known, known_accel)
    return counts


# -- decide ----------------------------------------------------------------------------
@njit
def weighted_sum(flat, base, offsets, weights, constant, n_positions, out):
    """``_weighted_sum`` alone: the slot controller's call where the link model ages the
    look-ups (``shape_and_actuate`` runs it itself otherwise)."""
    _weighted_sum(flat, base, offsets, weights, constant, n_positions, out)


@njit(inline="always")
def _weighted_sum(flat, base, offsets, weights, constant, n_positions, out):
    """Command and spacing error of every slot (``core/control.py``'s layout): slot t of
    column v reads the history sample at ``base + offsets[t, v]``, positions (t <
    ``n_positions``) relative to the column's own newest one; out[q, v] = sum over t of
    weights[q, t, v] x sample, plus constant[q, v] (einsum's order: t ascending from 0).

    Term by term over every column (t outer): ``offsets[t]`` and ``weights[q, t]`` are read
    in memory order. Column by column (each column's terms 8 kB apart at 1,024 slots) the
    same sums took 82 us a call against 17 on warm caches (1,024 slots, 8 terms); each
    column's sum still adds its terms in t order, so the result is the same to the bit."""
    n_terms, n = offsets.shape
    for v in range(n):
        out[0, v] = 0.0
        out[1, v] = 0.0
    for t in range(n_terms):
        relative = t < n_positions
        for v in range(n):
            sample = flat[base + offsets[t, v]]
            if relative:
                sample = sample - flat[base + v]  # the newest row's POSITION block first
            out[0, v] += weights[0, t, v] * sample
            out[1, v] += weights[1, t, v] * sample
    for v in range(n):
        out[0, v] = out[0, v] + constant[0, v]
        out[1, v] = out[1, v] + constant[1, v]


# -- shape: the limiters ---------------------------------------------------------------
@njit(inline="always")
def cruise_pace(command, cruising):
    """A head under the cruise law slows at most CRUISE_ACCEL_MPS2 (braking below free)."""
    for k in range(cruising.size):
        s = cruising[k]
        command[s] = _max(command[s], -CRUISE_ACCEL_MPS2)


@njit(inline="always")
def closing_fast(slots, ahead, position, link, length, speed, urgent):
    """``urgent[s]`` for each of ``slots``: it would close its bumper gap to the vehicle
    ahead within EMERGENCY_TTC_S at the present speeds, or is within EMERGENCY_GAP_M;
    False with nothing ahead (a NaN link compares False)."""
    for k in range(slots.size):
        s = slots[k]
        a = ahead[s]
        if a < 0:
            urgent[s] = False
            continue
        gap = (position[a] - position[s]) + (link[s] - length[a])
        closing = speed[s] - speed[a]
        urgent[s] = (gap < closing * EMERGENCY_TTC_S) or (gap < EMERGENCY_GAP_M)


@njit(inline="always")
def transition(command, error, rows, offset, rate, sensitivity, previous, max_decel,
               urgent_rows, has_ceiling, ceiling, max_jerk, max_accel, gap_rate, gap_accel,
               step_s, done):
    """``core/transition.py``'s limiter on the slots in transition (``rows``), in place:
    the wanted command (law plus hidden gaps, under ``ceiling``), jerk- and
    accel-limited unless urgent and braking harder; each hidden gap one step along its
    trapezoid; ``done[k]``: row k's gaps are all zero and its limiter no longer acts."""
    n_targets = offset.shape[0]
    step = max_jerk * step_s
    dv = gap_accel * step_s
    for k in range(rows.size):
        s = rows[k]
        hidden = sensitivity[0, k] * offset[0, k]
        for j in range(1, n_targets):
            hidden = hidden + sensitivity[j, k] * offset[j, k]
        wanted = command[s] + hidden
        if has_ceiling:
            wanted = _min(wanted, ceiling[s])
        error[s] = error[s] - offset[0, k]
        limited = _min(_max(wanted, previous[k] - step), previous[k] + step)
        limited = _min(_max(limited, -max_decel[s]), max_accel)
        if urgent_rows[k] and wanted < limited:
            limited = wanted
        command[s] = limited
        previous[k] = limited
        zero = True
        for j in range(n_targets):
            o = offset[j, k]
            target = -_sign(o) * _min(gap_rate, math.sqrt(2.0 * gap_accel * abs(o)))
            r = rate[j, k] + _min(_max(target - rate[j, k], -dv), dv)
            moved = o + r * step_s
            if _sign(moved) != _sign(o):
                moved = 0.0
                r = 0.0
            rate[j, k] = r
            offset[j, k] = moved
            if moved != 0.0:
                zero = False
        done[k] = zero and abs(limited - wanted) < 1e-9


@njit(inline="always")
def braking_ceiling(command, ceiling, in_transition):
    """Outside a transition the sensor-only law's ceiling binds at once (in one, the
    limiter reached it at bounded jerk)."""
    for s in range(command.size):
        if not in_transition[s]:
            command[s] = _min(command[s], ceiling[s])


@njit(inline="always")
def collision_braking(command, slots, urgent, ahead, position, link, length, speed):
    """Each of ``slots`` closing fast (``urgent``) brakes at least at the constant
    deceleration v_rel^2 / (2 (gap - EMERGENCY_GAP_M)); returns how many did."""
    count = 0
    for k in range(slots.size):
        s = slots[k]
        if not urgent[s]:
            continue
        a = ahead[s]
        gap = position[a] - position[s] + link[s] - length[a]
        closing = _max(speed[s] - speed[a], 0.0)
        needed = closing * closing / (2.0 * _max(gap - EMERGENCY_GAP_M, 0.1))
        command[s] = _min(command[s], -needed)
        count += 1
    return count


@njit(inline="always")
def stop_braking(command, slots, distance, engaged, controlled, speed):
    """Each CAV with a stop ``distance`` ahead brakes at v^2 / (2 (d - STOP_SHORT_M)) from
    when that reaches STOP_DECEL_MPS2 (``engaged`` from then on); returns how many did."""
    count = 0
    for k in range(slots.size):
        s = slots[k]
        v = speed[s]
        needed = v * v / (2.0 * _max(distance[k] - STOP_SHORT_M, 0.1))
        engaged[s] = engaged[s] or needed >= STOP_DECEL_MPS2
        if controlled[s] and engaged[s] and -needed < command[s]:
            command[s] = -needed
            count += 1
    return count


@njit(inline="always")
def merge_cap(command, slots, cap):
    for k in range(slots.size):
        s = slots[k]
        command[s] = _min(command[s], cap[k])


@njit(inline="always")
def accel_bounds(command, neg_max_decel, max_accel):
    for s in range(command.size):
        command[s] = _min(_max(command[s], neg_max_decel[s]), max_accel[s])


@njit(inline="always")
def top_speed(command, slots, max_speed, factor, speed, accel_to_speed, accel,
              command_to_speed):
    """The top speed as a bound on the command (so the lag relation still holds); above it
    a vehicle eases down at OVERSPEED_DECEL_MPS2."""
    for k in range(slots.size):
        s = slots[k]
        room = max_speed[s] * factor[s] - speed[s] - accel_to_speed[s] * accel[s]
        bound = _max(room / command_to_speed[s], -OVERSPEED_DECEL_MPS2)
        command[s] = _min(command[s], bound)


# -- actuate ---------------------------------------------------------------------------
@njit(inline="always")
def next_speed(accel_to_speed, accel, command_to_speed, command, speed, out):
    """v[k+1] = v[k] + dt (alpha a[k] + (1 - alpha) u[k]) (``core/vehicle.py``), never
    below 0."""
    for s in range(speed.size):
        out[s] = _max(accel_to_speed[s] * accel[s] + command_to_speed[s] * command[s]
                      + speed[s], 0.0)


@njit(inline="always")
def told_speeds(controlled, nxt, told, out):
    """What SUMO is told (the controlled slots' next speeds, in their order, into ``out``)
    and whether all of it is finite; ``told`` per slot keeps it for the next overrule
    check. ``out`` is the caller's: an array made here would be boxed for Python at every
    call (a look-up of its type by numba, about 0.5 us)."""
    finite = True
    for s in range(told.size):
        told[s] = np.nan
    for k in range(controlled.size):
        s = controlled[k]
        out[k] = nxt[s]
        told[s] = nxt[s]
        if not math.isfinite(nxt[s]):
            finite = False
    return finite


# -- the pipeline after remember -------------------------------------------------------
@njit
def shape_and_actuate(run_law, flat, base, offsets, weights, constant, n_positions, out,
                      cruising, controlled, check_urgent, collision, urgent, ahead,
                      slot_table, tr_rows, tr_offset, tr_rate, tr_sensitivity, tr_previous,
                      tr_max_decel, tr_limits, tr_done, tr_urgent, has_ceiling, ceiling,
                      in_transition, stop_slots, stop_distance, stop_engaged, is_controlled,
                      merge_slots, merge_caps, capped, told, told_out):
    """With ``run_law`` the laws first (``_weighted_sum`` into ``out``, the slot
    controller's layout); then every limiter, in the order of LIMITERS, on the command and
    spacing error in ``out`` and the lag; SUMO's speeds into ``told_out`` (one per
    controlled slot, in their order); returns (all finite, collision brakings, stop
    brakings). Without a link model the fleet's step after remember is this one call;
    with one, Python runs the law itself (``weighted_sum``, its look-ups aged) and the
    braking ceiling from its command before it. ``tr_limits``: (max_jerk, max_accel,
    gap_rate, gap_accel, step_s) of the transitions; ``slot_table``: the fleet's per-slot
    rows (``SLOT_ROWS``)."""
    if run_law:
        _weighted_sum(flat, base, offsets, weights, constant, n_positions, out)
    command, error = out[0], out[1]
    position, link = slot_table[POSITION_ROW], slot_table[LINK_ROW]
    length, speed = slot_table[LENGTH_ROW], slot_table[SPEED_ROW]
    neg_max_decel, max_accel = slot_table[NEG_MAX_DECEL_ROW], slot_table[MAX_ACCEL_ROW]
    max_speed, top_factor = slot_table[MAX_SPEED_ROW], slot_table[TOP_FACTOR_ROW]
    accel_to_speed, accel = slot_table[ACCEL_TO_SPEED_ROW], slot_table[ACCEL_ROW]
    command_to_speed, nxt = slot_table[COMMAND_TO_SPEED_ROW], slot_table[NEXT_ROW]
    previous_speed = slot_table[PREVIOUS_SPEED_ROW]
    cruise_pace(command, cruising)
    if check_urgent:
        closing_fast(controlled, ahead, position, link, length, speed, urgent)
    if tr_rows.size:
        for k in range(tr_rows.size):
            tr_urgent[k] = check_urgent and is_controlled[tr_rows[k]] and urgent[tr_rows[k]]
        transition(command, error, tr_rows, tr_offset, tr_rate, tr_sensitivity, tr_previous,
                   tr_max_decel, tr_urgent, has_ceiling, ceiling, tr_limits[0], tr_limits[1],
                   tr_limits[2], tr_limits[3], tr_limits[4], tr_done)
    if has_ceiling:
        for s in range(in_transition.size):
            in_transition[s] = False
        for k in range(tr_rows.size):  # a transition done this step is over already
            if not tr_done[k]:
                in_transition[tr_rows[k]] = True
        braking_ceiling(command, ceiling, in_transition)
    n_collision = 0
    if collision and check_urgent:
        n_collision = collision_braking(command, controlled, urgent, ahead, position, link,
                                        length, speed)
    n_stop = 0
    if stop_slots.size:
        n_stop = stop_braking(command, stop_slots, stop_distance, stop_engaged,
                              is_controlled, speed)
    merge_cap(command, merge_slots, merge_caps)
    accel_bounds(command, neg_max_decel, max_accel)
    top_speed(command, capped, max_speed, top_factor, speed, accel_to_speed, accel,
              command_to_speed)
    next_speed(accel_to_speed, accel, command_to_speed, command, speed, nxt)
    finite = told_speeds(controlled, nxt, told, told_out)
    for s in range(speed.size):
        previous_speed[s] = speed[s]
    return finite, n_collision, n_stop


# -- sense: who is ahead (the engine's formation step, every formation step) -----------
# Each numpy call there costs 5-10 us on the caches SUMO's step left cold, and the usual
# step changes nothing: one call each instead of about six numpy calls.
@njit
def leaders_ahead(gaps, range_m, ahead, unknown):
    """SUMO's leaders beyond ``range_m`` (a gap past it) are none (-1 in ``ahead``); the
    indices of those still -2 (no leader, or one the fleet does not hold) into
    ``unknown``; returns how many."""
    n = 0
    for j in range(ahead.size):
        if gaps[j] > range_m:
            ahead[j] = -1
        elif ahead[j] == -2:
            unknown[n] = j
            n += 1
    return n


@njit
def front_to_front(gaps, ahead, cav_slots, min_gap, length, out):
    """out[j] = gaps[j] + min_gap[cav j] + length[vehicle ahead] (slot 0's length where
    nothing is ahead): SUMO's gap less the follower's minGap, back to front to front."""
    for j in range(gaps.size):
        a = ahead[j]
        out[j] = gaps[j] + min_gap[cav_slots[j]] + length[a if a >= 0 else 0]


@njit
def links_moved(cav_slots, ahead, front_to_front_m, position, link_before, ahead_before,
                tolerance_m, link, moved):
    """Each CAV's link (front-to-front less the odometer difference; NaN with nothing
    ahead) and whether it moved: past ``tolerance_m`` of the one held, or another vehicle
    ahead than before; returns how many moved (0: the usual step)."""
    n = 0
    for j in range(cav_slots.size):
        s, a = cav_slots[j], ahead[j]
        if a == -1:
            link[j] = np.nan
            m = False
        else:
            link[j] = front_to_front_m[j] - (position[a] - position[s])
            m = not (abs(link[j] - link_before[s]) <= tolerance_m)  # NaN: moved
        m = m or a != ahead_before[s]
        moved[j] = m
        n += m
    return n



# -- the slot controller's columns (core/control.py), at a re-plan ---------------------
@njit
def lay_column(slot, n_pos, n_positions, role_targets, layout_target, layout_quantity,
               layout_delay, term_links, command_weight, error_weight, target, quantity,
               delay, link, weights, offsets, own_quantity, capacity, row_size, n_vehicles):
    """Column ``slot`` emptied (every term its own ``own_quantity`` now, unweighted,
    sensed), then a role's terms laid in: its first ``n_pos`` terms (positions) into rows
    0.., the rest from row ``n_positions``, each reading the slot of its role target
    ``role_targets[layout_target[j]]``, received on ``term_links[j]``; then the column's
    history offsets (``StateHistory.plan``). Returns the deepest delay in the column if
    one lies outside the history's 0..capacity - 1 steps, else -1."""
    for t in range(target.shape[0]):
        target[t, slot] = slot
        quantity[t, slot] = own_quantity
        delay[t, slot] = 0
        link[t, slot] = -1
        weights[0, t, slot] = 0.0
        weights[1, t, slot] = 0.0
    for j in range(layout_target.size):
        row = j if j < n_pos else n_positions + j - n_pos
        target[row, slot] = role_targets[layout_target[j]]
        quantity[row, slot] = layout_quantity[j]
        delay[row, slot] = layout_delay[j]
        link[row, slot] = term_links[j]
        weights[0, row, slot] = command_weight[j]
        weights[1, row, slot] = error_weight[j]
    deepest, outside = 0, False
    for t in range(target.shape[0]):
        d = delay[t, slot]
        deepest = max(deepest, d)
        outside = outside or d < 0 or d > capacity - 1
        offsets[t, slot] = (capacity - d) * row_size + quantity[t, slot] * n_vehicles + target[t, slot]
    return deepest if outside else -1


# -- the incident watch (sumo/incidents.py), after every SUMO step ---------------------
@njit
def hard_braking(speed, slots, before, dt, now, decel, hard):
    """now[j] = speed[slots[j]]; decel[j] = (before[j] - now[j]) / dt, numpy's expression
    (NaN where nothing was before); the indices j past 1 m/s^2 into ``hard``; returns how
    many (one call where the watch made six numpy calls a step)."""
    n = 0
    for j in range(slots.size):
        v = speed[slots[j]]
        now[j] = v
        d = (before[j] - v) / dt
        decel[j] = d
        if d > 1.0:
            hard[n] = j
            n += 1
    return n


_warm = False
_warm_comm = False


def warm(comm: bool = False) -> None:
    """Compile (or load from numba's cache) the pipelines the fleet's step calls, on a
    slot of each array type the fleet passes, so that no run pays the compiler inside its
    timed loop and a sweep's workers forked after this pay it never. Once per process.
    ``comm``: also what only a fleet with a link model calls (the cruise pace ahead of
    the braking ceiling); a run without one does not compile it (about 0.15 s of the first
    compile)."""
    global _warm, _warm_comm
    f, i, b = np.zeros(1), np.zeros(1, dtype=np.intp), np.zeros(1, dtype=np.bool_)
    none_i, none_f = np.zeros(0, dtype=np.intp), np.zeros(0)
    told = np.full(1, np.nan)
    table = np.zeros((len(SLOT_ROWS), 1))
    out = np.zeros((2, 1))
    grid = np.zeros((1, 0))
    law = (np.zeros(6), 0, np.zeros((1, 1), dtype=np.intp), np.zeros((2, 1, 1)),
           np.zeros((2, 1)), 1, out)
    if comm and not _warm_comm:  # the law apart, the cruise pace between it and the rest
        cruise_pace(np.zeros(1), np.zeros(0, dtype=np.intp))
        weighted_sum(*law)
        _warm_comm = True
    if _warm:
        return
    counts = np.zeros(1, dtype=np.int64)
    off = b.copy()
    remember(table, 0.1, told, counts, off, np.zeros((2, 3, 1)), 0, 1, none_i, none_f)
    overruled_slots(off, f, f, 0.1, told, f, counts.copy(), counts.copy(), none_i, none_f,
                    none_f.copy(), np.zeros(0, dtype=np.bool_))
    shape_and_actuate(True, *law, none_i, i, True, True, b.copy(), i - 1, table, none_i, grid,
                      grid.copy(), grid.copy(), none_f, f, np.ones(5),
                      np.zeros(0, dtype=np.bool_), np.zeros(0, dtype=np.bool_), False, none_f,
                      b.copy(), none_i, none_f, b.copy(), b, none_i, none_f, none_i, told,
                      f.copy())
    leaders_ahead(f, 1.0, i.copy(), i.copy())
    front_to_front(f, i, i, f, f, f.copy())
    links_moved(i, i, f, f, f, i, 0.01, f.copy(), b.copy())
    hard_braking(f, i, f, 0.1, f.copy(), f.copy(), i.copy())
    grid_i = np.zeros((1, 1), dtype=np.intp)
    lay_column(0, 0, 0, i, none_i, none_i, none_i, none_i, none_f, none_f, grid_i,
               grid_i.copy(), grid_i.copy(), grid_i.copy(), np.zeros((2, 1, 1)),
               grid_i.copy(), 0, 2, 3, 1)
    _warm = True
