"""One exercise per chapter whose expected answer is typed here by hand, from the memo's
working, and compared with what the bank computes from the derivation (issue 9: a bank entry
pointing at the wrong quantity would otherwise pass, since every other expected answer is
computed by the same library it checks).

Each entry names the memo section the formula comes from.  The formulas are written the way a
student would work them, not copied from the library: if the bank's ``quantity`` for one of
these exercises is changed to a neighbouring one (T22 for T23, link 2 for link 3, the printed
gravity sign), the comparison fails.
"""

import math

import pytest
import sympy as sp

from chain3dof_cli.exercises import instance
from chain3dof_cli.parameters import PRESETS

(m1, R, m2, l2, m3, l3, delta2, delta3, M2, M3, g,
 theta2, theta3, thetadot1, thetadot2, thetaddot1, thetaddot2, thetaddot3) = sp.symbols(
    "m1 R m2 l2 m3 l3 delta2 delta3 M2 M3 g theta2 theta3 thetadot1 thetadot2 "
    "thetaddot1 thetaddot2 thetaddot3")
s2, c2, c3 = sp.sin(theta2), sp.cos(theta2), sp.cos(theta3)
s23 = sp.sin(theta2 + theta3)

BY_HAND = {
    # Review of basic mechanics: a particle of link 2 at s moves on a circle of radius s*s2
    # about the column (speed s*s2*thetadot1) and on one of radius s about joint 2 (s*thetadot2),
    # at right angles, so v^2 = s^2 (s2^2 thetadot1^2 + thetadot2^2): c is the bracket.
    "link2-speed-quadratic": s2**2 * thetadot1**2 + thetadot2**2,
    # Calculation of actuator torques, for K2 = m2 l2^2 (s2^2 thetadot1^2 + thetadot2^2)/6:
    # d/dt dK/dthetadot2 = m2 l2^2 thetaddot2/3, dK/dtheta2 = m2 l2^2 s2 c2 thetadot1^2/3.
    "link2-T22": m2 * l2**2 / 3 * (thetaddot2 - s2 * c2 * thetadot1**2),
    # The upright column: shells of radius s, dm = 2 m s ds / r^2, K = I thetadot1^2 / 2 with
    # I = m r^2 / 2; the bank asks it of a column of the same material twice as wide, so
    # m = 4 m1 (same height) and r = 2 R.
    "column-kinetic-energy": (4 * m1) * (2 * R)**2 * thetadot1**2 / 4,
    # The second link (section 5, its exercise 5.1): the rod slid back to run from s = -l2/4
    # to s = 3 l2/4, dm = m2 ds / l2; v^2 = s^2 (s2^2 thetadot1^2 + thetadot2^2) on both sides
    # of joint 2, and the integral of s^2 dm is m2 (27 + 1) l2^2 / 192 = 7 m2 l2^2 / 48, so
    # K = 7 m2 l2^2 / 96 times the bracket. The parallel-axis route agrees: the centre at l2/4
    # gives m2 (l2/4)^2 / 2 = 3/96 of m2 l2^2, the turning about it (m2 l2^2/12) / 2 = 4/96.
    "counterbalanced-link2-kinetic-energy":
        7 * m2 * l2**2 / 96 * (s2**2 * thetadot1**2 + thetadot2**2),
    # The third and last link: the coefficient of thetaddot3 in T23 is the link's own
    # m l^2/3 plus the coupling m l2 l c3 / 2; the bank asks it of a link 3 of the same
    # material twice as long, so m = 2 m3 and l = 2 l3.
    "long-link3-I23": (2 * m3) * (2 * l3)**2 / 3 + (2 * m3) * l2 * (2 * l3) * c3 / 2,
    # Gravity (down the column): P2 = m2 g (l2/2) c2 and G = +dP/dtheta.
    "link2-gravity-torque": -m2 * g * l2 * s2 / 2,
    # Mass concentration: a point load a distance l along link 3 is at squared distance
    # l2^2 + 2 l2 l c3 + l^2 from joint 2 (law of cosines); the bank puts it halfway along
    # link 3, l = l3/2.
    "load3-I22": M3 * (l2**2 + l2 * l3 * c3 + l3**2 / 4),
    # Device with offsets: each point's squared distance from the column's axis, integrated:
    # the column m1 R^2/2; link 2 m2 (l2^2 s2^2/3 + delta2^2); link 3
    # m3 (l2^2 s2^2 + l2 l3 s2 s23 + l3^2 s23^2/3 + delta3^2).
    "offset-I11": (m1 * R**2 / 2 + m2 * (l2**2 * s2**2 / 3 + delta2**2)
                   + m3 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 * s23**2 / 3 + delta3**2)),
    # Summary (whole arm): I22 = m2 l2^2/3 + m3 (l2^2 + l2 l3 c3 + l3^2/3).
    "whole-I22": m2 * l2**2 / 3 + m3 * (l2**2 + l2 * l3 * c3 + l3**2 / 3),
    # Erratum: the load M3 in the device with offsets; the term the memo prints with l2 is
    # 2 M3 delta3 l3 s23 (placing the load at joint 3, l3 = 0, must remove it).
    "erratum-load3-offsets-coriolis": 2 * M3 * delta3 * l3 * s23,
}


@pytest.mark.parametrize("exercise_id", sorted(BY_HAND))
def test_expected_expression_equals_the_hand_worked_one(exercise_id):
    expected = instance(exercise_id).expected
    names = {str(s): s for s in BY_HAND[exercise_id].free_symbols}
    bank = expected.subs({s: names.get(str(s), s) for s in expected.free_symbols})
    assert sp.simplify(bank - BY_HAND[exercise_id]) == 0, (exercise_id, bank)


_PLAIN, _LOADED = PRESETS["no-offsets"][1], PRESETS["offsets-loaded"][1]
_RIGHT_ANGLE = math.sin(math.radians(90))

NUMBERS_BY_HAND = {
    # The upright column: tau11 = I1 thetaddot1, I1 = m1 R^2 / 2, at 180 deg/s^2 = pi rad/s^2.
    "column-torque-number": _PLAIN.m1 * _PLAIN.R**2 / 2 * math.pi,
    # Gravity compensation for load carried: P = M3 g (l2 c2 + l3 c23), so joint 3 sees
    # -M3 g l3 s23: theta = (0, 45, 45) deg, M3 = 2 kg on the arm without offsets.
    "load3-torque-number": -2.0 * 9.81 * _PLAIN.l3 * _RIGHT_ANGLE,
    # ... and joint 2 sees -M3 g (l2 s2 + l3 s23): theta = (0, 90, 0) deg, offsets-loaded.
    "unmodelled-load-torque": -_LOADED.M3 * 9.81 * (_LOADED.l2 + _LOADED.l3) * _RIGHT_ANGLE,
}


@pytest.mark.parametrize("exercise_id", sorted(NUMBERS_BY_HAND))
def test_expected_number_equals_the_hand_worked_one(exercise_id):
    assert instance(exercise_id).expected == pytest.approx(NUMBERS_BY_HAND[exercise_id], rel=1e-12)


def test_every_chapter_with_exercises_has_one_worked_by_hand():
    from chain3dof_cli.exercises import exercises

    worked = set(BY_HAND) | set(NUMBERS_BY_HAND)
    missing = {e.chapter for e in exercises()} - {e.chapter for e in exercises() if e.id in worked}
    assert not missing, sorted(missing)
