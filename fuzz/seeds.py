#!/usr/bin/env python3
"""Writes the hand-made starting inputs of the fuzz harness (fuzz/set_fuzzer.cpp) to a folder.

Each is a small scene in the harness's byte format (fuzz/README.md): springs, a falling body on
a floor, a rope on a moving pin, the grab, every force, the status, copies and queries, each
in double 3-D and float 2-D. fuzz/corpus/ is what libFuzzer's -merge=1 kept of these and of a
fuzzing run from them; this script is how to start again when the format changes.
Usage: python3 fuzz/seeds.py OUT_DIR
       python3 fuzz/seeds.py --regressions fuzz/regressions   (the inputs that broke the oracle)
"""

import os
import struct
import sys

# Opcodes (Run::Step) and the special values' indices (Special<T>), as the harness numbers them.
ADD_POINT, ADD_POINT_AT_REST, ADD_POINTS, ADD_SPRING, ADD_SPRING_L = 0, 1, 2, 3, 4
GRAVITY, DRAG, ANCHOR, SET_FORCE, GRAB, MOVE_GRAB, RELEASE, EXTERNAL = 5, 6, 7, 8, 9, 10, 11, 12
PIN, PIN_PATH, UNPIN, COLLIDER = 13, 14, 15, 16
SET_POSITION, SET_VELOCITY, SPEED_BOUND = 17, 18, 19
THREADS, PREPARE, COMMIT, STEP, STEPS, RESET_STATUS, USER_FORCE = 20, 21, 22, 23, 24, 25, 26
SWITCHES, QUERIES, STABILITY, FORCES, COPY = 27, 28, 29, 30, 31
SAVE_STEP_RESTORE, SAVE_CORRUPT_RESTORE, TOPOLOGY = 32, 33, 34
EULER, EULER_CROMER, VERLET, VELOCITY_VERLET, IMPLICIT_EULER = 0, 1, 2, 3, 4
IMPLICIT_SETTINGS = 0xF0  # the SWITCHES byte of UstawNiejawnyEuler
SPECIAL = {0.0: 0, 1.0: 2, -1.0: 3, 0.5: 4, 2.0: 5, 10.0: 6, -10.0: 7, 100.0: 8, 1000.0: 9,
           1e6: 10, 1e-3: 11, 1e-6: 12, 1e-9: 13, 0.1: 14, 9.81: 15, -9.81: 16, 0.3: 20,
           64.0: 21}
DT60, DT240, MAX, INF, NAN, TINY_DT = 17, 18, 22, 27, 29, 19


class Seed:
    def __init__(self, double):
        self.double = double
        self.dim = 3 if double else 2
        self.out = bytearray([0 if double else 1])

    def byte(self, *bs):
        self.out += bytes(b & 0xFF for b in bs)
        return self

    def value(self, x):
        """A value: its special index, a multiple of 1/8 in [-16, 16), or its raw bits."""
        if isinstance(x, tuple):  # ("special", index)
            return self.byte(x[1])
        if x in SPECIAL and not (x == 0.0 and str(x).startswith("-")):
            return self.byte(SPECIAL[x])
        if -16 <= x < 16 and float(x * 8).is_integer():
            return self.byte(96, int(x * 8))
        self.byte(208)
        self.out += struct.pack("<d" if self.double else "<f", x)
        return self

    def vec(self, *xs):
        xs = list(xs) + [0.0] * (self.dim - len(xs))
        for x in xs[: self.dim]:
            self.value(x)
        return self

    def op(self, code, *args):
        self.byte(code)
        for a in args:
            if isinstance(a, Idx):
                self.byte(a.i)
            elif isinstance(a, B):
                self.byte(a.b)
            elif isinstance(a, (list, tuple)) and not (len(a) == 2 and a[0] == "special"):
                self.vec(*a)
            else:
                self.value(a)
        return self


class Idx:  # an index argument
    def __init__(self, i):
        self.i = i


class B:  # a raw byte argument (kinds, counts, algorithms)
    def __init__(self, b):
        self.b = b


def special(i):
    return ("special", i)


def plane(s, point, normal, restitution, friction):
    """A static plane through point, normal towards the free side: COLLIDER's kind byte 0 (a plane,
    not moving, added), its point, normal, radius (read, unused by a plane), restitution and
    friction (AddCollider in the harness)."""
    s.op(COLLIDER, B(0), point, normal, 0.0, restitution, friction)


def two_springs(s, alg):
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_POINT, 1.0, [1.5, 0.0, 0.0], [0.0, 0.5, 0.0])
    s.op(ADD_POINT_AT_REST, 2.0, [0.0, 1.0, 0.0])
    s.op(ADD_SPRING_L, Idx(0), Idx(1), 100.0, 0.1, 1.0)
    s.op(ADD_SPRING, Idx(1), Idx(2), 10.0, 0.0)
    s.op(STEPS, B(7), special(DT240), B(alg))
    s.op(QUERIES, B(0), Idx(0))
    s.op(STABILITY, B(1), B(alg))


def falling_body(s, alg):
    for x, y in [(0, 1), (1, 1), (0, 2), (1, 2)]:
        s.op(ADD_POINT_AT_REST, 0.5, [float(x), float(y), 0.5])
    for a, b in [(0, 1), (0, 2), (1, 3), (2, 3), (0, 3), (1, 2)]:
        s.op(ADD_SPRING, Idx(a), Idx(b), 1000.0, 1.0)
    s.op(GRAVITY, [0.0, -9.81, 0.0])
    plane(s, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0.5, 0.3)
    s.op(SPEED_BOUND, B(0), 10.0)
    s.op(STEPS, B(7), 0.125, B(alg))
    s.op(STEPS, B(7), 0.125, B(alg))
    s.op(STABILITY, B(0), B(alg))


def rope_on_a_path(s, alg):
    for i in range(5):
        s.op(ADD_POINT_AT_REST, 0.1, [float(i) * 0.5, 0.0, 0.0])
    for i in range(4):
        s.op(ADD_SPRING, Idx(i), Idx(i + 1), 100.0, 0.5)
    s.op(PIN_PATH, Idx(0), B(1), B(1), [0.0, 0.0, 0.0], [1.0, 0.5, 0.0])  # r = a + b t
    s.op(PIN, Idx(4))
    s.op(GRAVITY, [0.0, -9.81, 0.0])
    s.op(STEPS, B(7), special(DT60), B(alg))
    s.op(UNPIN, Idx(4))
    s.op(STEPS, B(3), special(DT60), B(alg))
    s.op(QUERIES, B(1), Idx(4))


def grab_and_forces(s, alg):
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    s.op(ADD_POINT, 1.0, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_SPRING, Idx(0), Idx(1), 50.0, 0.5)
    s.op(GRAB, Idx(1), [2.0, 1.0, 0.0], 100.0, 10.0)
    s.op(DRAG, 0.1)
    s.op(ANCHOR, Idx(0), 10.0, [0.0, 0.0, 0.0])
    s.op(STEP, special(DT60), B(alg))
    s.op(MOVE_GRAB, [3.0, 1.0, 0.0], B(1), [1.0, 0.0, 0.0])
    s.op(EXTERNAL, Idx(0), [0.0, 5.0, 0.0])
    s.op(STEPS, B(4), special(DT60), B(alg))
    s.op(RELEASE)
    s.op(SET_FORCE, B(4), 0.5, [1.0, 0.0, 0.0], B(2), [0.5, 0.0, 0.0], 0.1)  # wind with a field
    s.op(USER_FORCE, B(1), [0.0, 0.0, 0.0], 1.0, 0.1)  # F = -k r - c v
    s.op(STEPS, B(4), special(DT60), B(alg))
    s.op(QUERIES, B(0), Idx(0))


def prepare_and_commit(s, alg):
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [1.0, 2.0, 0.0])
    s.op(ADD_POINT, 2.0, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_SPRING, Idx(0), Idx(1), 10.0, 0.0)
    s.op(PREPARE, special(DT60), B(alg))
    s.op(COMMIT)
    s.op(PREPARE, special(DT60), B(alg))
    s.op(SET_VELOCITY, Idx(1), [0.0, 1.0, 0.0])
    s.op(COMMIT)  # rejected: changed after PrzygotujRuch
    s.op(PREPARE, -1.0, B(alg))  # rejected
    s.op(STEP, special(DT60), B(0xF0))  # Algorytm(-1), rejected
    s.op(COPY, B(0x0B), special(DT60), B(alg))
    s.op(RESET_STATUS)
    s.op(FORCES, B(0), B(0), [0.5, 0.0, 0.0], 0.0)


def runaway(s, alg):
    big = 1e300 if s.double else 1e37
    s.op(ADD_POINT, 1.0, [big, 0.0, 0.0], [big, 0.0, 0.0])
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_SPRING, Idx(0), Idx(1), 1.0, 0.0)
    s.op(SPEED_BOUND, B(0), 1.0)
    s.op(STEPS, B(3), 1e6, B(alg))
    s.op(STABILITY, B(0), B(alg))
    s.op(RESET_STATUS)
    s.op(STEP, 1.0, B(alg))
    s.op(QUERIES, B(5), Idx(0))


def callbacks(s, alg):
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_POINT, 1.0, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_SPRING, Idx(0), Idx(1), 10.0, 0.1)
    s.op(USER_FORCE, B(3), [0.0, 1.0, 0.0])  # reads the set
    s.op(STEPS, B(2), special(DT60), B(alg))
    s.op(USER_FORCE, B(4), [0.0, 1.0, 0.0], B(1))  # changes the set: rejected, thrown out
    s.op(STEP, special(DT60), B(alg))
    s.op(COMMIT)
    s.op(USER_FORCE, B(4), [0.0, 1.0, 0.0], B(0))  # changes the set: rejected, swallowed
    s.op(STEP, special(DT60), B(alg))
    s.op(PIN_PATH, Idx(0), B(1), B(4), [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], B(1))
    s.op(STEP, special(DT60), B(alg))
    s.op(THREADS, B(1))
    s.op(SWITCHES, B(1 | 4))
    s.op(STEPS, B(2), special(DT60), B(alg))


def snapshots(s, alg):
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    s.op(ADD_POINT, 1.0, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    s.op(ADD_POINT_AT_REST, 2.0, [0.0, 1.0, 0.0])
    s.op(ADD_SPRING, Idx(0), Idx(1), 50.0, 0.5)
    s.op(ADD_SPRING_L, Idx(1), Idx(2), 10.0, 0.0, 2.0)
    s.op(ANCHOR, Idx(2), 10.0, [0.0, 0.0, 0.0])
    s.op(GRAB, Idx(1), [2.0, 1.0, 0.0], 100.0, 10.0)
    s.op(PIN_PATH, Idx(0), B(1), B(1), [0.0, 0.0, 0.0], [1.0, 0.5, 0.0])
    plane(s, [0.0, -1.0, 0.0], [0.0, 1.0, 0.0], 0.5, 0.3)
    s.op(EXTERNAL, Idx(2), [0.0, 5.0, 0.0])
    s.op(STEP, special(DT60), B(alg))
    s.op(SAVE_STEP_RESTORE, B(4), special(DT60), B(alg))
    for kind in range(5):  # a byte, a truncation, the version, padding, sizeof(T) or D
        s.byte(SAVE_CORRUPT_RESTORE, kind, 40 + 13 * kind, 0, 3 + kind)
    s.byte(SAVE_CORRUPT_RESTORE, 5, 60, 0, 1, 0x40, 0x41)  # two payload bytes, checksum redone
    s.byte(SAVE_CORRUPT_RESTORE, 6, 0, 0, 1)  # another type's snapshot
    s.byte(SAVE_CORRUPT_RESTORE, 7, 0, 0, 12).byte(*b"PMSS", 1, 0, 0, 0, 8, 3, 0, 0)  # raw
    s.op(SAVE_STEP_RESTORE, B(3), special(DT240), B(alg))


def implicit_settings(s, alg):
    """A stiff body falling, stepped by implicit Euler under settings: tolerance 1e-3, a cap of
    20 iterations, 2 Newton iterations, the multigrid from 0 points; then two rejected ones (a
    tolerance above 1, a cap above 10^9) and steps of alg."""
    for x, y in [(0, 1), (1, 1), (0, 2), (1, 2)]:
        s.op(ADD_POINT_AT_REST, 0.5, [float(x), float(y), 0.5])
    for a, b in [(0, 1), (0, 2), (1, 3), (2, 3), (0, 3), (1, 2)]:
        s.op(ADD_SPRING, Idx(a), Idx(b), 1e6, 1.0)
    s.op(GRAVITY, [0.0, -9.81, 0.0])
    s.op(SWITCHES, B(IMPLICIT_SETTINGS), 1e-3, B(19), B(1), B(1))
    s.op(STEPS, B(7), special(DT60), B(IMPLICIT_EULER))
    s.op(SWITCHES, B(IMPLICIT_SETTINGS), 2.0, B(19), B(1), B(1))
    s.op(SWITCHES, B(IMPLICIT_SETTINGS), 0.5, B(0xF0), B(0), B(0))
    s.op(SAVE_STEP_RESTORE, B(2), special(DT60), B(IMPLICIT_EULER))
    s.op(STEPS, B(3), special(DT240), B(alg))


SCENES = [two_springs, falling_body, rope_on_a_path, grab_and_forces, prepare_and_commit,
          runaway, callbacks, snapshots, implicit_settings]


# ---- Regressions: each input that broke the oracle, written out readably (fuzz/regressions/) ----


def first_order_speed_before_contact():
    """A body falls onto a floor in explicit Euler steps of 1 s under a 10 m/s speed bound. Step 2
    prepares v = -19.6 m/s, the floor turns it into +9.8 m/s (restitution 0.5): no committed speed
    passes the bound, yet Status().krokPonadGranica = 2. The first-order step checks its state
    before pins and contacts change it."""
    s = Seed(True)
    s.op(ADD_POINT_AT_REST, 1.0, [0.0, 0.5, 0.0])
    s.op(GRAVITY, [0.0, -9.81, 0.0])
    plane(s, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0.5, 0.0)
    s.op(SPEED_BOUND, B(0), 10.0)
    s.op(STEPS, B(1), 1.0, B(EULER))
    return s


def first_order_path_velocity_overflow():
    """A point pinned on the path r(t) = (1e300 sin(1e10 t), 0, 0): one Euler-Cromer step of
    1e-12 s gives it the finite position 1e298 m and the velocity (r(t+dt) - r(t)) / dt = inf,
    and Status() reports no non-finite step. The first-order step checks before the pins move."""
    s = Seed(True)
    s.op(ADD_POINT_AT_REST, 1.0, [0.0, 0.0, 0.0])
    s.op(PIN_PATH, Idx(0), B(1), B(2), [0.0, 0.0, 0.0], [1e300, 0.0, 0.0], 1e10)
    s.op(STEP, 1e-12, B(EULER_CROMER))
    return s


def first_order_contact_overflow():
    """A point at y = -1e308 under a floor through y = 1e308: the contact moves it by the depth
    -2e308 = -inf, so one explicit Euler step leaves it at (NaN, inf, NaN), and Status() reports
    no non-finite step: the first-order step checks before contact resolution."""
    s = Seed(True)
    s.op(ADD_POINT_AT_REST, 1.0, [0.0, -1e308, 0.0])
    plane(s, [0.0, 1e308, 0.0], [0.0, 1.0, 0.0], 0.5, 0.5)
    s.op(STEP, 1e-3, B(EULER))
    return s


def noexcept_rejected_step_commits():
    """Under -fno-exceptions with a handler that returns: PrzygotujRuch(1/60) prepares a motion,
    then Krok(-1) is rejected (dt <= 0) and yet commits that earlier motion (NumerKroku 0 -> 1):
    Krok calls WykonajRuch whenever a motion is prepared, also when its own PrzygotujRuch was
    rejected. With exceptions Krok throws before that."""
    s = Seed(True)
    s.op(ADD_POINT, 1.0, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    s.op(PREPARE, special(DT60), B(VELOCITY_VERLET))
    s.op(STEP, -1.0, B(VELOCITY_VERLET))
    return s


def float_stability_limit_slow():
    """Diagnoza() of five points and five springs in float 2-D, after 8 steps that blew it up to
    2^38 m/s, takes 0.2-0.5 s in a release build (0.1 ms in double; Diagnoza asks
    MaksymalnyStabilnyKrok), seconds under the fuzzer: libFuzzer's timeout. The Lanczos iteration
    of stability.hpp (NajwyzszyMod) stops when the top Ritz value changes by less than 1e-9 of
    itself over 8 steps, which float's rounding (1.2e-7) never gives: it runs all 400 steps (16 in
    double), with an eigenvalue solve of the growing tridiagonal every 8 and a 400 x 400 one with
    vectors at the end, for a 10-dimensional problem."""
    s = Seed(False)
    for x, y in [(0, 1), (1, 1), (0, 2), (1, 2)]:
        s.op(ADD_POINT_AT_REST, 0.5, [float(x), float(y)])
    for a, b, k, c in [(0, 1, 1000.0, 1.0), (0, 2, 1000.0, 1.0), (1, 3, 1000.0, 1.0),
                       (2, 3, 0.0, 1.0), (0, 3, 1000.0, 0.375)]:
        s.op(ADD_SPRING, Idx(a), Idx(b), k, c)
    s.op(ADD_POINT_AT_REST, 1.0, [1000.0, 1.0])
    s.op(GRAVITY, [0.0, -9.81])
    s.op(STEPS, B(7), 0.125, B(VELOCITY_VERLET))
    for _ in range(3):
        s.op(STABILITY, B(0), B(0))  # Diagnoza
        s.op(STABILITY, B(1), B(VELOCITY_VERLET))  # GranicaStabilnosci
    return s


def collapsed_spring_stability_limit_slow():
    """Two points of 0.5 kg 1e-100 m apart joined by a spring of rest length 1 m (k = 100 N/m):
    GranicaStabilnosci takes 0.5 s in a release build (0.2 ms at 1e-8 m apart), so six queries
    pass libFuzzer's timeout. Its Lanczos iteration runs all 400 steps: the compressed spring's
    transverse stiffness k (1 - L/|d|) = -1e102 dwarfs the axial mode w^2 = 400 / s^2. At 1e-20 m
    apart it stops early but reports omegaMax = 0 and krok = 2.5 s, where the axial mode limits
    velocity Verlet to 0.1 s (found by hand while reducing the fuzzer's timeout)."""
    s = Seed(True)
    s.op(ADD_POINT_AT_REST, 0.5, [0.0, 0.0, 0.0])
    s.op(ADD_POINT_AT_REST, 0.5, [0.0, 1e-100, 0.0])
    s.op(ADD_SPRING_L, Idx(0), Idx(1), 100.0, 0.1, 1.0)
    for alg in (VELOCITY_VERLET, VERLET, EULER_CROMER, EULER, VELOCITY_VERLET, VERLET):
        s.op(STABILITY, B(1), B(alg))
    return s


def restore_of_overflowed_time():
    """An empty set stepped twice by the largest float (a valid dt) has Czas() = inf with a finite
    state (no point): ZapiszStan writes it, PrzywrocStan then rejects its own snapshot ("czas =
    inf must be finite"). The steps never report the time's overflow, and a snapshot of a state
    the set holds without complaint cannot be restored."""
    s = Seed(False)
    s.op(STEPS, B(1), special(MAX), B(VELOCITY_VERLET))
    s.op(SAVE_STEP_RESTORE, B(0), special(DT60), B(VELOCITY_VERLET))
    return s


def snapshot_of_finite_state_with_nan_force():
    """Two points 1.7e184 m apart on a spring (k = 0.1 N/m, c = 1 N s/m, L = 0): the spring's
    exact formula (SilaSprezyny, forces/spring.hpp) takes |d| = d.norm(), which overflows to inf
    above 1.3e154 m, and gives F = inf * 0 = NaN (the fast sweep gives the finite 1.7e183 N).
    With the reference sweep on, PrzygotujRuch caches that F(t); ZapiszStan saves the finite
    state with it, and PrzywrocStan rejects its own snapshot ("sila ... must be finite").
    Reduced by libFuzzer (-minimize_crash)."""
    s = Seed(True)
    s.op(SWITCHES, B(4))  # UstawPrzemiatanieReferencyjne(true): the plain loop
    s.op(ADD_POINT_AT_REST, 9.81, [0.0, 0.0, -1.7e184])
    s.op(ADD_POINT_AT_REST, 0.5, [-1.0, 0.0, 0.0])
    s.op(ADD_SPRING_L, Idx(0), Idx(1), 0.1, 1.0, 0.0)
    s.op(PREPARE, 1e6, B(VELOCITY_VERLET))
    s.op(SAVE_STEP_RESTORE, B(0), special(DT60), B(VELOCITY_VERLET))
    return s


def removed_pinned_point_kept_in_pin_model():
    """The harness's own model: UsunPunkty removed a pinned point (the set dropped its pin, as it
    should), but the model kept its pins under the old indices, and the next check reported
    "PunktyPrzypiete are not the points pinned". The model now renumbers its pins as the set
    renumbers its points."""
    s = Seed(True)
    s.op(ADD_POINT_AT_REST, 1.0, [0.0, 0.0, 0.0])
    s.op(ADD_POINT_AT_REST, 1.0, [1.0, 0.0, 0.0])
    s.op(ADD_POINT_AT_REST, 1.0, [2.0, 0.0, 0.0])
    s.op(PIN, Idx(0))
    s.op(PIN, Idx(2))
    s.op(TOPOLOGY, B(0), Idx(0))  # UsunPunkty({0}): the pin of 2 is now 1's
    s.op(STEP, 1e-3, B(VELOCITY_VERLET))
    return s


REGRESSIONS = [first_order_speed_before_contact, first_order_path_velocity_overflow,
               first_order_contact_overflow, noexcept_rejected_step_commits,
               float_stability_limit_slow, collapsed_spring_stability_limit_slow,
               restore_of_overflowed_time, snapshot_of_finite_state_with_nan_force,
               removed_pinned_point_kept_in_pin_model]


def main():
    if sys.argv[1] == "--regressions":
        out = sys.argv[2]
        os.makedirs(out, exist_ok=True)
        for regression in REGRESSIONS:
            name = regression.__name__.replace("_", "-")
            with open(os.path.join(out, name), "wb") as f:
                f.write(regression().out)
        return
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for scene in SCENES:
        for double in (True, False):
            for alg in (EULER_CROMER, VERLET, VELOCITY_VERLET, EULER):
                s = Seed(double)
                scene(s, alg)
                name = f"{scene.__name__}-{'d3' if double else 'f2'}-{alg}"
                with open(os.path.join(out, name), "wb") as f:
                    f.write(s.out)


if __name__ == "__main__":
    main()
