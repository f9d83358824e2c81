"""The memo's printed equations against the derivation: exactly the errata differ.

Every equation transcribed in :mod:`chain3dof_cli.memo.transcription` either equals its derived quantity
exactly, or is listed in :mod:`chain3dof_cli.memo.errata`, differs from the derivation, and is
amended there into the derived expression.  No more, no less.
"""

import pytest

from chain3dof_cli.memo import errata
from chain3dof_cli.memo import transcription as memo
from chain3dof_cli.symbolic.algebra import same

EQUATION_IDS = [eq.id for eq in memo.EQUATIONS]


def _same(a, b):
    if hasattr(a, "shape"):
        return a.shape == b.shape and all(same(x, y) for x, y in zip(a, b))
    return same(a, b)


@pytest.mark.parametrize("id", EQUATION_IDS)
def test_printed_equation_agrees_unless_it_is_an_erratum(id):
    eq = memo.equation(id)
    derived = eq.derived
    if id in errata.BY_ID:
        assert not _same(eq.value, derived), f"{id} is listed as an erratum but agrees"
        assert _same(errata.BY_ID[id].correct, derived), f"{id}: the correction is wrong"
    else:
        assert _same(eq.value, derived), f"{id} differs from the derivation: an erratum?"


def test_every_erratum_names_a_transcribed_equation_once():
    ids = [erratum.id for erratum in errata.ERRATA]
    assert len(ids) == len(set(ids))
    assert set(ids) <= set(EQUATION_IDS)


@pytest.mark.parametrize("id", EQUATION_IDS)
def test_margin_marks_are_exactly_the_places_an_erratum_amends(id):
    marked = set(memo.marks(memo.equation(id).page))
    amended = {n for n, _ in errata.BY_ID[id].fixes} if id in errata.BY_ID else set()
    assert marked == amended


@pytest.mark.parametrize("erratum", errata.ERRATA, ids=lambda e: e.id)
def test_erratum_kind_matches_its_evidence(erratum):
    assert erratum.kind in errata.KINDS
    correct = errata.dimensions(erratum.correct)
    assert len(correct) == 1, "a correction must be dimensionally sound"
    if erratum.kind == errata.SIGN:
        assert erratum.equation.quantity.step == "gravity"
        assert same(erratum.printed + erratum.correct, 0)
    if erratum.kind == errata.SUBSTANTIVE:
        assert errata.load_at_joint3(erratum.printed)
        assert not errata.load_at_joint3(erratum.correct)


@pytest.mark.parametrize("erratum", [e for e in errata.ERRATA if e.kind == errata.SIGN],
                         ids=lambda e: e.id)
def test_printed_gravity_torque_doubles_the_fall(erratum):
    held = errata.held_still(erratum.id)
    assert held.correct == 0
    assert held.released != 0
    assert (held.printed - 2 * held.released).equals(0)
